// The environment checker: shapes, seed determinism of reset and step, thread
// independence, and clear errors for malformed actions.
#include <gtest/gtest.h>

#include "env/error.hpp"
#include "env/generators.hpp"
#include "env/site_pool.hpp"
#include "env/rng.hpp"
#include "env/task_allocation_env.hpp"
#include "test_support.hpp"

namespace mrta {

namespace {
EnvDef small_def(int threads = 1) {
  EnvDef def;
  def.batch = 6;
  def.waypoints = 20;
  def.threads = threads;
  return def;
}

Labels random_labels(int m, int n, int k, std::uint64_t seed) {
  Pcg64 rng(seed);
  Labels labels(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) labels(i, j) = static_cast<int>(rng.below(static_cast<std::uint64_t>(k)));
  return labels;
}

Batch random_probabilities(int m, int n, int k, std::uint64_t seed) {
  Pcg64 rng(seed);
  Batch p(m, n, k);
  for (Eigen::Index r = 0; r < p.data.rows(); ++r) {
    for (int c = 0; c < k; ++c) p.data(r, c) = rng.uniform() + 0.1;
    p.data.row(r) /= p.data.row(r).sum();
  }
  return p;
}
// 60 uniform sites on a 10 m square map with 3 docks; distances `stretch` times the straight line.
std::shared_ptr<const SitePool> square_map(double stretch) {
  auto pool = std::make_shared<SitePool>();
  pool->name = "square";
  Pcg64 rng(5);
  pool->sites = 10.0 * uniform_points(60, rng);
  pool->starts = Points(3, 2);
  pool->starts << 0, 0, 10, 0, 5, 10;
  Points all(63, 2);
  all << pool->sites, pool->starts;
  const DistanceMatrix straight(all);
  std::vector<double> entries;
  for (int i = 0; i < 63; ++i)
    for (int j = 0; j < 63; ++j) entries.push_back(stretch * straight(i, j));
  pool->distances = DistanceMatrix::from_entries(63, entries, "square");
  pool->frame.scale = 10.0;
  return pool;
}
}  // namespace

TEST(TaskAllocationEnv, ResetGivesShapedUnitSquareObservation) {
  TaskAllocationEnv env(small_def());
  const Observation& obs = env.reset(3);
  EXPECT_EQ(obs.waypoints.m, 6);
  EXPECT_EQ(obs.waypoints.n, 20);
  EXPECT_EQ(obs.waypoints.c, 2);
  EXPECT_EQ(obs.waypoints.data.rows(), 120);
  EXPECT_GE(obs.waypoints.data.minCoeff(), 0.0);
  EXPECT_LE(obs.waypoints.data.maxCoeff(), 1.0);
  EXPECT_EQ(obs.info.names.size(), 6u);
  EXPECT_EQ(obs.info.seed, 3u);
}

TEST(TaskAllocationEnv, ResetDrawsNumpyExactInstances) {
  // Instance m of reset(seed) is rows m·N..m·N+N-1 of default_rng(seed).random((M·N, 2)), normalised.
  TaskAllocationEnv env(small_def());
  const Observation& obs = env.reset(1234);
  Pcg64 rng(1234);
  const Points all = uniform_points(6 * 20, rng);
  for (int m = 0; m < 6; ++m) {
    const Points raw = all.middleRows(m * 20, 20);
    const Points unit = Normalisation::fit(raw).apply(raw);
    EXPECT_TRUE(obs.waypoints.instance(m).isApprox(unit)) << "instance " << m;
    EXPECT_DOUBLE_EQ(obs.info.scales[m], Normalisation::fit(raw).scale);
  }
}

TEST(TaskAllocationEnv, SameSeedSameEpisode) {
  TaskAllocationEnv a(small_def()), b(small_def());
  EXPECT_EQ(a.reset(11).waypoints.data, b.reset(11).waypoints.data);
  EXPECT_NE(a.reset(11).waypoints.data, b.reset(12).waypoints.data);
  a.reset(11);
  b.reset(11);
  const Labels labels = random_labels(6, 20, 3, 4);
  const Batch probabilities = random_probabilities(6, 20, 3, 5);
  const StepResult ra = a.step(labels, &probabilities), rb = b.step(labels, &probabilities);
  for (int m = 0; m < 6; ++m) {
    EXPECT_EQ(ra.r0(m), rb.r0(m));
    EXPECT_EQ(ra.rc(m), rb.rc(m));
    EXPECT_EQ(ra.plans[m].routes, rb.plans[m].routes);
  }
}

TEST(TaskAllocationEnv, ResultsIdenticalOnOneOrManyThreads) {
  for (const std::string planner : {"two-opt", "ils"}) {
    EnvDef one = small_def(1), many = small_def(4);
    one.planner = many.planner = planner;
    one.planner_options.ils_iterations = many.planner_options.ils_iterations = 50;
    TaskAllocationEnv a(one), b(many);
    a.reset(5);
    b.reset(5);
    const Labels labels = random_labels(6, 20, 3, 6);
    for (int step = 0; step < 3; ++step) {
      const StepResult ra = a.step(labels), rb = b.step(labels);
      for (int m = 0; m < 6; ++m) {
        EXPECT_EQ(ra.r0(m), rb.r0(m)) << planner;
        EXPECT_EQ(ra.plans[m].routes, rb.plans[m].routes) << planner;
      }
    }
  }
}

// S samples per instance, some repeating a robot's subset: planned per
// instance with a memo (6 instances on 1 or 2 threads) or per row (one
// instance at a time on 2 threads, fewer instances than workers), every plan
// is the row planned alone.
TEST(TaskAllocationEnv, SamplesSharingSubsetsGetThePlansOfEachAlone) {
  Labels labels = random_labels(6 * 4, 20, 3, 8);
  for (int r = 0; r < 24; r += 4) {
    labels.row(r + 1) = labels.row(r);
    labels.row(r + 2) = labels.row(r);
    labels(r + 2, 5) = (labels(r + 2, 5) + 1) % 3;  // one waypoint moves: one robot keeps its subset
  }
  std::vector<StepResult> results;
  for (int threads : {1, 2}) {
    TaskAllocationEnv env(small_def(threads));
    env.reset(9);
    results.push_back(env.step(labels));
  }
  TaskAllocationEnv by_instance(small_def(2));
  by_instance.reset(9);
  StepResult one_at_a_time;
  one_at_a_time.plans.resize(24);
  for (int m = 0; m < 6; ++m) {
    const StepResult& part = by_instance.step(labels, nullptr, {m, 1});
    for (int r = 4 * m; r < 4 * m + 4; ++r) one_at_a_time.plans[r] = part.plans[r];
  }
  results.push_back(one_at_a_time);
  TaskAllocationEnv reference(small_def(1));
  const Observation& obs = reference.reset(9);
  Router alone(make_planner("two-opt"));
  for (int r = 0; r < 24; ++r) {
    Plan plan;
    alone.route(DistanceMatrix(Points(obs.waypoints.instance(r / 4))), std::span<const int>(labels.row(r).data(), 20),
                reference.problem(), 0, plan);
    for (const StepResult& result : results) {
      EXPECT_EQ(result.plans[r].routes, plan.routes) << "row " << r;
      EXPECT_EQ(result.plans[r].cost, plan.cost) << "row " << r;
    }
  }
}

TEST(TaskAllocationEnv, StepReturnsEveryRewardPartPerInstance) {
  TaskAllocationEnv env(small_def());
  env.reset(2);
  Labels labels = random_labels(6, 20, 3, 7);
  labels.row(0).setZero();  // instance 0: robots 1 and 2 get nothing
  const StepResult& r = env.step(labels);
  ASSERT_EQ(r.plans.size(), 6u);
  for (int m = 0; m < 6; ++m) {
    EXPECT_TRUE(r.terminated[m]);
    EXPECT_EQ(r.plans[m].routes.size(), 3u);
    EXPECT_GT(r.r0(m), 0.0);
    EXPECT_TRUE(std::isfinite(r.rc(m)));
    double sum = 0;
    for (double length : r.plans[m].route_lengths) sum += length;
    EXPECT_NEAR(r.r0(m), sum, 1e-12);
  }
  EXPECT_TRUE(r.degenerate(0));
  // One-hot Rc of the all-zero instance: nothing cut, maximally non-orthogonal.
  EXPECT_DOUBLE_EQ(r.mincut[0].cut, -1.0);
}

TEST(TaskAllocationEnv, FixedInstancesKeepTheirScaleAndDepot) {
  Instance a = uniform_instance(15, 1), b = uniform_instance(15, 2);
  a.waypoints *= 100.0;
  EnvDef def;
  def.problem.depot = DepotKind::shared;
  def.problem.depot_index = 0;
  TaskAllocationEnv env(def, {a, b});
  EXPECT_EQ(env.batch(), 2);
  EXPECT_EQ(env.waypoints(), 15);
  const Observation& obs = env.reset(0);
  EXPECT_DOUBLE_EQ(obs.info.scales[0], Normalisation::fit(a.waypoints).scale);
  EXPECT_NEAR(obs.info.scales[0], 100.0 * Normalisation::fit(a.waypoints / 100.0).scale, 1e-9);
  EXPECT_EQ(env.allocatable_rows().size(), 14u);
  Labels labels = random_labels(2, 15, 3, 1);
  labels(0, 0) = -7;  // the depot's label is ignored
  const StepResult& r = env.step(labels);
  for (int k = 0; k < 3; ++k)
    for (int node : r.plans[0].routes[k]) EXPECT_NE(node, 0);
}

TEST(TaskAllocationEnv, RejectsMalformedActions) {
  TaskAllocationEnv env(small_def());
  EXPECT_THROW(env.step(random_labels(6, 20, 3, 1)), Error);  // before reset
  env.reset(0);
  EXPECT_THROW(env.step(random_labels(5, 20, 3, 1)), Error);
  EXPECT_THROW(env.step(random_labels(6, 19, 3, 1)), Error);
  Labels labels = random_labels(6, 20, 3, 1);
  labels(2, 5) = 3;
  try {
    env.step(labels);
    FAIL() << "label 3 accepted with K = 3";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("of instance 2"), std::string::npos) << e.what();
  }
  labels(2, 5) = 0;
  const Batch wrong_k = random_probabilities(6, 20, 4, 2);
  EXPECT_THROW(env.step(labels, &wrong_k), Error);
  Batch nan = random_probabilities(6, 20, 3, 2);
  nan.data(3, 1) = std::nan("");
  EXPECT_THROW(env.step(labels, &nan), Error);
}

TEST(TaskAllocationEnv, RejectsBadConfiguration) {
  EnvDef def = small_def();
  def.problem.robots = 0;
  EXPECT_THROW(TaskAllocationEnv{def}, Error);
  def = small_def();
  def.problem.robots = 21;
  EXPECT_THROW(TaskAllocationEnv{def}, Error);
  def = small_def();
  def.planner = "concorde";
  EXPECT_THROW(TaskAllocationEnv{def}, Error);
  def = small_def();
  def.kappa = 0;
  EXPECT_THROW(TaskAllocationEnv{def}, Error);
  EXPECT_THROW(TaskAllocationEnv(small_def(), {uniform_instance(10, 1), uniform_instance(11, 1)}), Error);
  EXPECT_THROW(TaskAllocationEnv(small_def(), {}), Error);
}

TEST(TaskAllocationEnv, StartsDepotUsesDocks) {
  EnvDef def = small_def();
  def.problem.depot = DepotKind::starts;
  def.starts = Points(3, 2);
  def.starts << 0.0, 0.0, 1.0, 0.0, 0.5, 1.0;
  TaskAllocationEnv env(def);
  env.reset(1);
  EXPECT_EQ(env.distances(0).size(), 23);
  const StepResult& r = env.step(random_labels(6, 20, 3, 3));
  EXPECT_GT(r.r0(0), 0.0);
  def.starts = Points(2, 2);
  EXPECT_THROW(TaskAllocationEnv{def}, Error);
}

TEST(TaskAllocationEnv, MapModeDrawsSitesInTheMapFrameAndPlansOnThePoolsDistances) {
  EnvDef def = small_def();
  def.sites = square_map(1.0);
  TaskAllocationEnv env(def);
  const Observation& obs = env.reset(9);
  ASSERT_EQ(obs.waypoints.m, 6);
  ASSERT_EQ(obs.waypoints.n, 20);
  EXPECT_EQ(obs.info.names[0], "square-s9-0");
  for (int m = 0; m < 6; ++m) {
    EXPECT_EQ(obs.info.scales[m], 10.0);
    for (int i = 0; i < 20; ++i) {
      // Every waypoint is a site, seen in the map's frame (metres / 10), not re-fitted per instance.
      const Eigen::RowVector2d metres = 10.0 * obs.waypoints.instance(m).row(i);
      bool is_site = false;
      for (int s = 0; s < 60; ++s) is_site |= (def.sites->sites.row(s) - metres).norm() < 1e-12;
      EXPECT_TRUE(is_site) << m << ", " << i;
    }
  }

  // A pool with every distance doubled doubles every length exactly: the plans
  // are made on the pool's distances, not on the coordinates.
  EnvDef stretched = def;
  stretched.sites = square_map(2.0);
  TaskAllocationEnv twice(stretched);
  twice.reset(9);
  const Labels labels = random_labels(6, 20, 3, 4);
  const StepResult straight = env.step(labels);
  const StepResult& doubled = twice.step(labels);
  for (int m = 0; m < 6; ++m) {
    EXPECT_EQ(doubled.r0(m), 2.0 * straight.r0(m));
    EXPECT_EQ(doubled.plans[m].routes, straight.plans[m].routes);
    EXPECT_EQ(doubled.rc(m), straight.rc(m));  // Rc lives on the waypoints' κ-NN graph
  }
}

TEST(TaskAllocationEnv, MapModeIsSeededAndThreadIndependentAndUsesThePoolsDocks) {
  EnvDef def = small_def(1);
  def.sites = square_map(1.5);
  def.problem.depot = DepotKind::starts;
  TaskAllocationEnv one(def);
  def.threads = 2;
  TaskAllocationEnv two(def);
  const Labels labels = random_labels(6, 20, 3, 8);
  EXPECT_EQ(one.reset(3).waypoints.data, two.reset(3).waypoints.data);
  EXPECT_EQ(one.distances(0).size(), 23);
  EXPECT_EQ(one.distances(0)(20, 21), 1.5 * 10.0 / 10.0);  // docks 0 and 1 are 10 m apart
  const StepResult a = one.step(labels);
  const StepResult& b = two.step(labels);
  for (int m = 0; m < 6; ++m) EXPECT_EQ(a.r0(m), b.r0(m));
  EXPECT_NE(one.reset(4).waypoints.data, two.reset(3).waypoints.data);
}

TEST(TaskAllocationEnv, MapModeRejectsTooFewSitesAndFixedInstances) {
  EnvDef def = small_def();
  def.sites = square_map(1.0);
  def.waypoints = 61;
  EXPECT_NE(test::error_of([&] { TaskAllocationEnv{def}; }).find("61 waypoints per instance, but map square has only 60"),
            std::string::npos);
  def.waypoints = 20;
  EXPECT_THROW((TaskAllocationEnv{def, {uniform_instance(20, 1)}}), Error);
}

TEST(TaskAllocationEnv, AResetMayAskForAnotherKAndN) {
  EnvDef def = small_def();
  def.features = WaypointLayout::relative;
  TaskAllocationEnv env(def);
  const Observation& obs = env.reset(4, {5, 30});
  EXPECT_EQ(env.robots(), 5);
  EXPECT_EQ(env.waypoints(), 30);
  EXPECT_EQ(obs.features.n, 30);
  EXPECT_EQ(obs.features.c, feature_count(WaypointLayout::relative));
  EXPECT_EQ(obs.robots.n, 5);
  EXPECT_EQ(obs.robots.c, robot_feature_count());
  EXPECT_EQ(env.step(random_labels(6, 30, 5, 1)).plans.front().routes.size(), 5u);
  // Labels for the old K are out of range now.
  EXPECT_THROW(env.step(random_labels(6, 20, 3, 1)), Error);
  // A problem the options cannot pose is refused, and the last reset stays.
  EXPECT_THROW(env.reset(4, {40, 30}), Error);
  EXPECT_EQ(env.robots(), 5);
  EXPECT_EQ(env.waypoints(), 30);
  // Back to the defaults: the same instances as a fresh environment draws.
  TaskAllocationEnv fresh(def);
  EXPECT_EQ(env.reset(4).features.data, fresh.reset(4).features.data);
}

TEST(TaskAllocationEnv, SeveralSamplesPerInstanceAreRowsOfTheirInstance) {
  TaskAllocationEnv env(small_def());
  env.reset(8);
  const Labels single = random_labels(6, 20, 3, 2);
  Labels doubled(12, 20);
  for (int m = 0; m < 6; ++m) {
    doubled.row(2 * m) = single.row(m);
    doubled.row(2 * m + 1) = random_labels(1, 20, 3, 10 + m).row(0);
  }
  TaskAllocationEnv again(small_def());
  again.reset(8);
  const StepResult one = again.step(single);
  const StepResult& both = env.step(doubled);
  ASSERT_EQ(both.plans.size(), 12u);
  for (int m = 0; m < 6; ++m) {
    // Sample 0 of instance m is instance m's own allocation; sample 1 another one of the same waypoints.
    EXPECT_DOUBLE_EQ(both.plans[2 * m].route_lengths.size(), 3u);
    EXPECT_NE(both.r0(2 * m), both.r0(2 * m + 1));
  }
  // Row 0 is seeded as instance 0's single row: the same plan.
  EXPECT_EQ(both.plans[0].routes, one.plans[0].routes);
  EXPECT_THROW(env.step(Labels(7, 20)), Error);  // not whole groups of instances
}

TEST(TaskAllocationEnv, RandomStartsDrawDocksPerInstanceAndTokensShowThem) {
  EnvDef def = small_def();
  def.problem.depot = DepotKind::starts;
  def.random_starts = true;
  TaskAllocationEnv env(def);
  const Observation& obs = env.reset(3, {4, 0});
  ASSERT_EQ(obs.docks.size(), 6u);
  EXPECT_EQ(obs.docks[0].rows(), 4);
  EXPECT_FALSE(obs.docks[0].isApprox(obs.docks[1]));
  EXPECT_EQ(env.distances(0).size(), 24);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(obs.robots.instance(0)(k, 0), 1.0);  // has_dock
    EXPECT_DOUBLE_EQ(obs.robots.instance(0)(k, 1), obs.docks[0](k, 0));
  }
  EXPECT_GT(env.step(random_labels(6, 20, 4, 3)).r0(0), 0.0);
  def.problem.depot = DepotKind::none;
  EXPECT_THROW(TaskAllocationEnv{def}, Error);  // random docks need the starts depot kind
}

TEST(TaskAllocationEnv, ClusteredAndMixedDistributionsDrawOtherInstances) {
  EnvDef def = small_def();
  def.batch = 40;
  const Batch uniform = TaskAllocationEnv(def).reset(6).waypoints;
  def.distribution = Distribution::clustered;
  const Batch clustered = TaskAllocationEnv(def).reset(6).waypoints;
  def.distribution = Distribution::mixed;
  TaskAllocationEnv mixed_env(def);
  const Observation& mixed = mixed_env.reset(6);
  EXPECT_NE(uniform.data, clustered.data);
  int clustered_names = 0;
  for (const auto& name : mixed.info.names) clustered_names += name.rfind("clustered", 0) == 0 ? 1 : 0;
  // Each instance picks with one fair coin: 40 draws all alike would be a broken coin.
  EXPECT_GT(clustered_names, 5);
  EXPECT_LT(clustered_names, 35);
  EXPECT_EQ(TaskAllocationEnv(def).reset(6).waypoints.data, mixed.waypoints.data);
}

}  // namespace mrta
