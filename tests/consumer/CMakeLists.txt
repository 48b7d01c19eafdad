# A project outside mrta's tree, built against the installed package by the
# install.consumer test (tests/consumer/check_install.cmake).
cmake_minimum_required(VERSION 3.25)
project(mrta_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(mrta CONFIG REQUIRED)
add_executable(train_own_agent train_own_agent.cpp)
target_link_libraries(train_own_agent PRIVATE mrta::mrta)
