// The ranks of a job and what they exchange: the seam between mrta's
// learners and benchmarks and a message-passing engine (MPI, or none).
//
// Every collective here is one exchange: each rank contributes bytes and gets
// every rank's contribution, in rank order. A rank that hits an error calls
// fail(message) instead, which takes part in the same exchange; the others then
// throw PeerFailure. Since all ranks run the same sequence of exchanges, a
// failure between two exchanges always meets the others at the next one, so a
// bad input on one rank ends the whole job with its message, never a hang.
// finish() is the job's last exchange, so a failure after everyone's last data
// exchange is heard too.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "env/error.hpp"

namespace mrta::distributed {

// Another rank failed; what() names the ranks and their messages. Every rank
// throws it at the same exchange, so no rank is left waiting.
class PeerFailure : public Error {
 public:
  using Error::Error;
};

// What this rank exchanged so far (payload bytes, not the engine's headers).
struct ExchangeStats {
  std::int64_t exchanges = 0;
  std::int64_t bytes_sent = 0;      // this rank's contributions
  std::int64_t bytes_received = 0;  // every rank's contributions, its own included
  double seconds = 0.0;             // wall time inside exchanges, waiting for slower ranks included
};

class Communicator {
 public:
  virtual ~Communicator() = default;
  virtual int rank() const = 0;  // 0 .. size() - 1
  virtual int size() const = 0;

  // Collective: every rank's bytes, in rank order. PeerFailure if any rank failed.
  std::vector<std::string> exchange(std::string_view mine);
  // Collective: every rank's doubles, concatenated in rank order (any count per
  // rank), into `all`, whose storage is reused from call to call (a training
  // step's gradients are megabytes: no new pages each step).
  void allgather(std::span<const double> mine, std::vector<double>& all);
  std::vector<double> allgather(std::span<const double> mine);
  // This rank failed with `message`: tells the others at their next exchange
  // and returns every failure met there, this one included ("" when alone:
  // the caller's own message is the whole story). After it, or after a
  // PeerFailure, the communicator exchanges nothing more.
  std::string fail(std::string_view message);
  // Collective: the job's last exchange (PeerFailure if a rank failed after the others' last one).
  void finish();

  const ExchangeStats& stats() const { return stats_; }

  // What each rank says before its bytes: whether it failed (its bytes are
  // then its message) and how many bytes it sends.
  struct Header {
    std::int64_t failed = 0, bytes = 0;
  };

 protected:
  // The engine's two collectives: every rank's header, in rank order; then
  // every rank's bytes, concatenated in rank order into `out` (sized by the headers).
  virtual void exchange_headers(const Header& mine, std::vector<Header>& all) = 0;
  virtual void exchange_bytes(std::span<const char> mine, const std::vector<Header>& all, char* out) = 0;

 private:
  // One exchange into `out` (resized); the headers say who sent what. Throws PeerFailure on a failure but `failing`.
  const std::vector<Header>& checked_exchange(std::span<const char> mine, bool failing, std::vector<char>& out);
  std::string failures(const std::vector<char>& bytes) const;  // the failed ranks' messages in `bytes`
  ExchangeStats stats_;
  std::vector<Header> headers_;
  std::vector<char> bytes_;
  bool over_ = false;  // failed or finished: no more exchanges
};

// A job of one rank: every exchange returns this rank's own bytes.
class SoloCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }

 protected:
  void exchange_headers(const Header& mine, std::vector<Header>& all) override { all.assign(1, mine); }
  void exchange_bytes(std::span<const char> mine, const std::vector<Header>&, char* out) override {
    std::copy(mine.begin(), mine.end(), out);
  }
};

// A plain, one-process run's communicator: the calling thread's own (it keeps
// buffers), so calls made on several threads at once do not share one.
Communicator& solo();

}  // namespace mrta::distributed
