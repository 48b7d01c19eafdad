# Fuzzes one target for SECONDS (cmake -DFUZZER=... -DCORPUS=... -DWORK=...
# -DSECONDS=... [-DSEEDS=folder] -P explore.cmake), starting from its committed
# corpus and SEEDS (both untouched): new inputs go to WORK/corpus, findings to WORK/findings.
# A crash, leak, timeout, out-of-memory or harness finding fails, printing the
# input in hex (and as text when it is short and printable) so CI's log holds it.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/findings)
# -timeout: an input that runs for 20 s is a hang. -rss_limit_mb: 2 GB for the
# whole process, and the same for a single allocation (libFuzzer's malloc limit),
# so a size read from a file cannot make mrta allocate before checking it.
execute_process(COMMAND ${FUZZER} -max_total_time=${SECONDS} -timeout=20 -rss_limit_mb=2048
                        -print_final_stats=1 -artifact_prefix=${WORK}/findings/ ${WORK}/corpus ${CORPUS} ${SEEDS}
                RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  file(GLOB findings ${WORK}/findings/*)
  foreach(finding IN LISTS findings)
    file(SIZE ${finding} bytes)
    file(READ ${finding} hex HEX)
    message("finding ${finding} (${bytes} bytes), hex: ${hex}")
    if(bytes LESS 4096)
      file(STRINGS ${finding} lines)
      message("as text: ${lines}")
    endif()
  endforeach()
  message(FATAL_ERROR "${FUZZER} failed (${result}); reproduce with: ${FUZZER} <finding>")
endif()
