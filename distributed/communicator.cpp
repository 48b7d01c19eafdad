#include "distributed/communicator.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstring>
#include <map>

namespace mrta::distributed {

namespace {

// "rank 1 of 3: <message>", one line per distinct message ("ranks 1, 2 of 3: ..."),
// or just the message when every rank failed with it.
std::string describe_failures(const std::vector<std::pair<int, std::string>>& failures, int size) {
  std::map<std::string, std::vector<int>> by_message;
  for (const auto& [rank, message] : failures) by_message[message].push_back(rank);
  if (by_message.size() == 1 && static_cast<int>(failures.size()) == size) return by_message.begin()->first;
  std::string text;
  for (const auto& [message, ranks] : by_message) {
    if (!text.empty()) text += "; ";
    text += fmt::format("{} {} of {}: {}", ranks.size() == 1 ? "rank" : "ranks", fmt::join(ranks, ", "), size, message);
  }
  return text;
}

}  // namespace

std::vector<Communicator::Contribution> Communicator::checked_exchange(bool failed, std::string_view bytes) {
  if (over_) throw Error("distributed: an exchange after the job failed or finished");
  const auto start = std::chrono::steady_clock::now();
  std::vector<Contribution> all = exchange_contributions(failed, bytes);
  stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++stats_.exchanges;
  stats_.bytes_sent += static_cast<std::int64_t>(bytes.size());
  for (const auto& c : all) stats_.bytes_received += static_cast<std::int64_t>(c.bytes.size());
  return all;
}

std::vector<std::string> Communicator::exchange(std::string_view mine) {
  std::vector<Contribution> all = checked_exchange(false, mine);
  std::vector<std::pair<int, std::string>> failures;
  for (std::size_t r = 0; r < all.size(); ++r)
    if (all[r].failed) failures.emplace_back(static_cast<int>(r), all[r].bytes);
  if (!failures.empty()) {
    over_ = true;
    throw PeerFailure(describe_failures(failures, size()));
  }
  std::vector<std::string> bytes;
  bytes.reserve(all.size());
  for (auto& c : all) bytes.push_back(std::move(c.bytes));
  return bytes;
}

std::vector<double> Communicator::allgather(std::span<const double> mine) {
  const std::vector<std::string> all =
      exchange(std::string_view(reinterpret_cast<const char*>(mine.data()), mine.size_bytes()));
  std::size_t count = 0;
  for (const auto& bytes : all) count += bytes.size() / sizeof(double);
  std::vector<double> values(count);
  std::size_t at = 0;
  for (const auto& bytes : all) {
    std::memcpy(values.data() + at, bytes.data(), bytes.size());
    at += bytes.size() / sizeof(double);
  }
  return values;
}

std::string Communicator::fail(std::string_view message) {
  if (over_ || size() == 1) return "";  // alone, the caller's own report is the whole story
  const std::vector<Contribution> all = checked_exchange(true, message);
  over_ = true;
  std::vector<std::pair<int, std::string>> failures;
  for (std::size_t r = 0; r < all.size(); ++r)
    if (all[r].failed) failures.emplace_back(static_cast<int>(r), all[r].bytes);
  return describe_failures(failures, size());
}

void Communicator::finish() {
  if (over_ || size() == 1) return;
  exchange("");
  over_ = true;
}

Communicator& solo() {
  static SoloCommunicator communicator;
  return communicator;
}

}  // namespace mrta::distributed
