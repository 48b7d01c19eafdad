#include "distributed/communicator.hpp"

#include <gtest/gtest.h>

#include "distributed/same_job.hpp"
#include "distributed/share.hpp"
#include "distributed/thread_team.hpp"

namespace mrta::distributed {
namespace {

TEST(Share, BlocksCoverEveryItemOnceInRankOrder) {
  for (int items : {0, 1, 5, 8, 13})
    for (int ranks = 1; ranks <= 5; ++ranks) {
      int next = 0;
      for (int r = 0; r < ranks; ++r) {
        const Share s = share_of(items, r, ranks);
        EXPECT_EQ(s.begin, next);
        EXPECT_LE(s.count, items / ranks + 1);
        EXPECT_GE(s.count, items / ranks);
        next = s.end();
      }
      EXPECT_EQ(next, items);
    }
}

TEST(Communicator, AllgatherConcatenatesInRankOrder) {
  std::vector<std::vector<double>> seen(3);
  const auto outcomes = test::run_ranks(3, [&](Communicator& comm) {
    std::vector<double> mine(static_cast<std::size_t>(comm.rank()), 10.0 * comm.rank());  // rank r gives r values
    seen[static_cast<std::size_t>(comm.rank())] = comm.allgather(mine);
  });
  for (const auto& o : outcomes) EXPECT_EQ(o, "");
  for (const auto& s : seen) EXPECT_EQ(s, (std::vector<double>{10.0, 20.0, 20.0}));
}

TEST(Communicator, StatsCountThisRanksBytes) {
  const auto outcomes = test::run_ranks(2, [&](Communicator& comm) {
    comm.allgather(std::vector<double>(4, 1.0));
    EXPECT_EQ(comm.stats().exchanges, 1);
    EXPECT_EQ(comm.stats().bytes_sent, 32);
    EXPECT_EQ(comm.stats().bytes_received, 64);
  });
  EXPECT_EQ(outcomes, (std::vector<std::string>{"", ""}));
}

TEST(Communicator, AFailingRankEndsEveryRankWithItsMessage) {
  const auto outcomes = test::run_ranks(3, [&](Communicator& comm) {
    if (comm.rank() == 1) throw Error("run.toml line 3: bad value");
    comm.exchange("step 1");  // ranks 0 and 2 wait here, and hear rank 1 instead of hanging
    ADD_FAILURE() << "rank " << comm.rank() << " went on after a peer failed";
  });
  for (const auto& o : outcomes) EXPECT_EQ(o, "rank 1 of 3: run.toml line 3: bad value");
}

TEST(Communicator, AFailureAfterTheOthersLastExchangeIsHeardAtFinish) {
  const auto outcomes = test::run_ranks(2, [&](Communicator& comm) {
    comm.exchange("last");
    if (comm.rank() == 0) throw Error("disk full writing metrics.csv");
  });
  EXPECT_EQ(outcomes[0], "rank 0 of 2: disk full writing metrics.csv");
  EXPECT_EQ(outcomes[1], "rank 0 of 2: disk full writing metrics.csv");
}

TEST(Communicator, TheSameFailureOnEveryRankIsToldOnce) {
  const auto outcomes = test::run_ranks(2, [&](Communicator&) { throw Error("--steps must be at least 1"); });
  EXPECT_EQ(outcomes[0], "--steps must be at least 1");
}

TEST(SameJob, ADifferentSettingIsAnErrorOnEveryRankNamingIt) {
  const auto outcomes = test::run_ranks(3, [&](Communicator& comm) {
    check_same_job(comm, "config", comm.rank() == 2 ? "agent moe\nlr 0.5\n" : "agent moe\nlr 0.01\n");
  });
  for (const auto& o : outcomes) {
    EXPECT_NE(o.find("rank 2 of 3 runs another job than rank 0"), std::string::npos) << o;
    EXPECT_NE(o.find("line 2 ('lr 0.5' against rank 0's 'lr 0.01')"), std::string::npos) << o;
  }
  EXPECT_EQ(test::run_ranks(2, [](Communicator& comm) { check_same_job(comm, "config", "same\n"); }),
            (std::vector<std::string>{"", ""}));
}

TEST(SameJob, TheBuildFingerprintIsStableAndFnvIsTheReferenceHash) {
  EXPECT_EQ(build_fingerprint(), build_fingerprint());
  EXPECT_NE(build_fingerprint(), "unknown");
  EXPECT_EQ(fnv1a_hex(""), "cbf29ce484222325");  // FNV-1a 64's offset basis
  EXPECT_EQ(fnv1a_hex("a"), "af63dc4c8601ec8c");
}

TEST(Solo, ExchangesReturnItsOwnBytesAndFailureIsSilent) {
  Communicator& one = solo();
  EXPECT_EQ(one.exchange("x"), std::vector<std::string>{"x"});
  EXPECT_EQ(one.fail("anything"), "");
  EXPECT_EQ(one.exchange("still works"), std::vector<std::string>{"still works"});
}

}  // namespace
}  // namespace mrta::distributed
