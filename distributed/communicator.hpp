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
  // Collective: every rank's doubles, concatenated in rank order (any count per rank).
  std::vector<double> allgather(std::span<const double> mine);
  // This rank failed with `message`: tells the others at their next exchange
  // and returns every failure met there, this one included ("" when alone:
  // the caller's own message is the whole story). After it, or after a
  // PeerFailure, the communicator exchanges nothing more.
  std::string fail(std::string_view message);
  // Collective: the job's last exchange (PeerFailure if a rank failed after the others' last one).
  void finish();

  const ExchangeStats& stats() const { return stats_; }

 protected:
  struct Contribution {
    bool failed = false;
    std::string bytes;
  };
  // One exchange in the engine: every rank's (failed, bytes), in rank order.
  virtual std::vector<Contribution> exchange_contributions(bool failed, std::string_view bytes) = 0;

 private:
  std::vector<Contribution> checked_exchange(bool failed, std::string_view bytes);
  ExchangeStats stats_;
  bool over_ = false;  // failed or finished: no more exchanges
};

// A job of one rank: every exchange returns this rank's own bytes.
class SoloCommunicator final : public Communicator {
 public:
  int rank() const override { return 0; }
  int size() const override { return 1; }

 protected:
  std::vector<Contribution> exchange_contributions(bool failed, std::string_view bytes) override {
    return {{failed, std::string(bytes)}};
  }
};

// A plain, one-process run's communicator (shared; it holds no state that matters).
Communicator& solo();

}  // namespace mrta::distributed
