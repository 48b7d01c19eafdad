// A job of R ranks inside one test process: each rank a thread with its own
// Communicator, exchanging through shared slots behind a barrier. It follows
// the same protocol as MPI (distributed/communicator.hpp), so learners and
// benchmarks can be checked on 1..4 ranks without mpirun, and under the sanitizers.
#pragma once

#include <barrier>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "distributed/communicator.hpp"
#include "env/error.hpp"

namespace mrta::test {

class ThreadTeam {
 public:
  explicit ThreadTeam(int ranks) : slots_(static_cast<std::size_t>(ranks)), barrier_(ranks) {}

  class Rank final : public distributed::Communicator {
   public:
    Rank(ThreadTeam& team, int rank) : team_(team), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return static_cast<int>(team_.slots_.size()); }

   protected:
    std::vector<Contribution> exchange_contributions(bool failed, std::string_view bytes) override {
      team_.slots_[static_cast<std::size_t>(rank_)] = {failed, std::string(bytes)};
      team_.barrier_.arrive_and_wait();  // every slot written
      std::vector<Contribution> all;
      for (const auto& [f, b] : team_.slots_) all.push_back({f, b});
      team_.barrier_.arrive_and_wait();  // every slot read before the next exchange writes
      return all;
    }

   private:
    ThreadTeam& team_;
    int rank_;
  };

 private:
  std::vector<std::pair<bool, std::string>> slots_;
  std::barrier<> barrier_;
};

// Runs job(rank) on `ranks` threads, as main() would: an mrta::Error on a rank
// is told to the others (fail), a PeerFailure ends that rank. Returns each
// rank's outcome: "" for success, else the error text main would print.
inline std::vector<std::string> run_ranks(int ranks, const std::function<void(distributed::Communicator&)>& job) {
  ThreadTeam team(ranks);
  std::vector<std::string> outcomes(static_cast<std::size_t>(ranks));
  std::vector<std::jthread> threads;
  for (int r = 0; r < ranks; ++r)
    threads.emplace_back([&, r] {
      ThreadTeam::Rank comm(team, r);
      try {
        job(comm);
        comm.finish();
      } catch (const distributed::PeerFailure& e) {
        outcomes[static_cast<std::size_t>(r)] = e.what();
      } catch (const Error& e) {
        const std::string every = comm.fail(e.what());
        outcomes[static_cast<std::size_t>(r)] = every.empty() ? e.what() : every;
      }
    });
  threads.clear();  // joins
  return outcomes;
}

}  // namespace mrta::test
