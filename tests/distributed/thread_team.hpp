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
  explicit ThreadTeam(int ranks)
      : headers_(static_cast<std::size_t>(ranks)), bytes_(static_cast<std::size_t>(ranks)), barrier_(ranks) {}

  class Rank final : public distributed::Communicator {
   public:
    Rank(ThreadTeam& team, int rank) : team_(team), rank_(rank) {}
    int rank() const override { return rank_; }
    int size() const override { return static_cast<int>(team_.headers_.size()); }

   protected:
    void exchange_headers(const Header& mine, std::vector<Header>& all) override {
      team_.headers_[static_cast<std::size_t>(rank_)] = mine;
      team_.barrier_.arrive_and_wait();  // every header written
      all = team_.headers_;
      team_.barrier_.arrive_and_wait();  // every header read before the bytes' turn
    }
    void exchange_bytes(std::span<const char> mine, const std::vector<Header>&, char* out) override {
      team_.bytes_[static_cast<std::size_t>(rank_)] = mine;
      team_.barrier_.arrive_and_wait();  // every rank's bytes in view
      for (const auto& bytes : team_.bytes_) out = std::copy(bytes.begin(), bytes.end(), out);
      team_.barrier_.arrive_and_wait();  // every copy done before a rank's buffer changes
    }

   private:
    ThreadTeam& team_;
    int rank_;
  };

 private:
  using Header = distributed::Communicator::Header;
  std::vector<Header> headers_;
  std::vector<std::span<const char>> bytes_;  // each rank's own buffer, read in place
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
