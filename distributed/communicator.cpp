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

std::span<const char> bytes_of(std::string_view text) { return {text.data(), text.size()}; }

}  // namespace

std::string Communicator::failures(const std::vector<char>& bytes) const {
  std::vector<std::pair<int, std::string>> failed;
  std::int64_t at = 0;
  for (std::size_t r = 0; r < headers_.size(); ++r) {
    if (headers_[r].failed)
      failed.emplace_back(static_cast<int>(r), std::string(bytes.data() + at, static_cast<std::size_t>(headers_[r].bytes)));
    at += headers_[r].bytes;
  }
  return failed.empty() ? "" : describe_failures(failed, size());
}

const std::vector<Communicator::Header>& Communicator::checked_exchange(std::span<const char> mine, bool failing,
                                                                        std::vector<char>& out) {
  if (over_) throw Error("distributed: an exchange after the job failed or finished");
  const auto start = std::chrono::steady_clock::now();
  exchange_headers({failing ? 1 : 0, static_cast<std::int64_t>(mine.size())}, headers_);
  std::int64_t total = 0;
  bool failed = false;
  for (const Header& h : headers_) {
    total += h.bytes;
    failed = failed || h.failed != 0;
  }
  out.resize(static_cast<std::size_t>(total));
  exchange_bytes(mine, headers_, out.data());
  stats_.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ++stats_.exchanges;
  stats_.bytes_sent += static_cast<std::int64_t>(mine.size());
  stats_.bytes_received += total;
  if (failed && !failing) {
    over_ = true;
    throw PeerFailure(failures(out));
  }
  return headers_;
}

std::vector<std::string> Communicator::exchange(std::string_view mine) {
  checked_exchange(bytes_of(mine), false, bytes_);
  std::vector<std::string> all;
  std::int64_t at = 0;
  for (const Header& h : headers_) {
    all.emplace_back(bytes_.data() + at, static_cast<std::size_t>(h.bytes));
    at += h.bytes;
  }
  return all;
}

void Communicator::allgather(std::span<const double> mine, std::vector<double>& all) {
  checked_exchange({reinterpret_cast<const char*>(mine.data()), mine.size_bytes()}, false, bytes_);
  // Through bytes_, which keeps its storage: the doubles land where the caller's vector already has room.
  all.resize(bytes_.size() / sizeof(double));
  std::memcpy(all.data(), bytes_.data(), bytes_.size());
}

std::vector<double> Communicator::allgather(std::span<const double> mine) {
  std::vector<double> all;
  allgather(mine, all);
  return all;
}

std::string Communicator::fail(std::string_view message) {
  if (over_ || size() == 1) return "";  // alone, the caller's own report is the whole story
  checked_exchange(bytes_of(message), true, bytes_);
  over_ = true;
  return failures(bytes_);
}

void Communicator::finish() {
  if (over_ || size() == 1) return;
  exchange("");
  over_ = true;
}

Communicator& solo() {
  // One per thread: a communicator keeps buffers, and plain runs on several threads must not share them.
  thread_local SoloCommunicator communicator;
  return communicator;
}

}  // namespace mrta::distributed
