#include "benchmarks/suite/bench_runner.hpp"

#include <memory>

#include "learners/agent_allocator.hpp"
#include "solvers/allocator.hpp"
#include "distributed/share.hpp"
#include "solvers/search_allocator.hpp"

namespace mrta::bench {

namespace {

// Each repetition of an agent is one draw from its policy, not the best of many.
class PolicySample final : public Allocator {
 public:
  PolicySample(std::unique_ptr<Agent> agent, bool force) : agent_(std::move(agent), InferenceDef{.force = force}) {}
  std::string_view name() const override { return agent_.name(); }
  void set_docks(const Points& docks) override { agent_.set_docks(docks); }
  std::vector<int> allocate(const Points& points, const ProblemDef& problem, std::uint64_t seed) override {
    return agent_.sample(points, problem, seed);
  }

 private:
  AgentAllocator agent_;
};

std::unique_ptr<Allocator> make_method_allocator(const Method& method) {
  if (!method.agent.empty()) {
    auto agent = resolve_agent(method.agent, default_models_dir());
    if (method.sample) return std::make_unique<PolicySample>(std::move(agent), method.force);
    return std::make_unique<AgentAllocator>(std::move(agent), InferenceDef{.augment = method.augment, .force = method.force});
  }
  if (method.allocator == "search") return std::make_unique<SearchAllocator>(method.search);
  return make_allocator(method.allocator);
}

BenchRow row_of(const Cell& cell, const std::string& method) {
  BenchRow row;
  row.suite = cell.suite;
  row.instance = cell.name;
  row.waypoints = cell.waypoints;
  row.robots = cell.problem.robots;
  row.objective = std::string(to_string(cell.problem.objective));
  row.depot = depot_name(cell.problem);
  row.distance = cell.metric == Metric::tsplib ? "tsplib" : "euclidean";
  row.method = method;
  return row;
}

// [cost, seconds, degenerate, K, K route sizes] per solution, and back.
void encode(const SolutionSummary& s, std::vector<double>& out) {
  out.insert(out.end(), {s.cost, s.seconds, s.degenerate ? 1.0 : 0.0, static_cast<double>(s.route_sizes.size())});
  out.insert(out.end(), s.route_sizes.begin(), s.route_sizes.end());
}
std::vector<SolutionSummary> decode(const std::vector<double>& values) {
  std::vector<SolutionSummary> all;
  for (std::size_t at = 0; at < values.size();) {
    SolutionSummary s{values[at], values[at + 1], values[at + 2] != 0.0, {}};
    const auto robots = static_cast<std::size_t>(values[at + 3]);
    for (std::size_t k = 0; k < robots; ++k) s.route_sizes.push_back(static_cast<int>(values[at + 4 + k]));
    at += 4 + robots;
    all.push_back(std::move(s));
  }
  return all;
}

}  // namespace

std::vector<SolutionSummary> run_method(const Cell& cell, const Method& method, int repetitions, WorkerPool& pool,
                                        distributed::Communicator& job) {
  const distributed::Share mine = distributed::share_of(repetitions, job.rank(), job.size());
  // One allocator per worker: agents keep activations, allocators scratch.
  std::vector<std::unique_ptr<Allocator>> allocators(static_cast<std::size_t>(pool.workers()));
  std::vector<SolutionSummary> solutions(static_cast<std::size_t>(mine.count));
  pool.run(mine.count, [&, first = mine.begin](int i, int worker) {
    const int r = first + i;
    auto& allocator = allocators[static_cast<std::size_t>(worker)];
    if (!allocator) allocator = make_method_allocator(method);
    SolveDef def;
    def.problem = cell.problem;
    def.metric = cell.metric;
    def.seed = static_cast<std::uint64_t>(r);
    def.refine = method.refine;
    def.samples = method.samples;
    solutions[static_cast<std::size_t>(i)] = summary_of(solve(cell.instance(r), def, *allocator));
  });
  std::vector<double> encoded;
  for (const SolutionSummary& s : solutions) encode(s, encoded);
  return decode(job.allgather(encoded));
}

BenchRow measure(const Cell& cell, const Method& method, int repetitions, WorkerPool& pool,
                 distributed::Communicator& job) {
  BenchRow row = row_of(cell, method.label);
  summarise(run_method(cell, method, repetitions, pool, job), row);
  return row;
}

BenchRow published_row(const Cell& cell, const std::string& method, double cost) {
  BenchRow row = row_of(cell, method);
  row.source = "published";
  row.mean_cost = cost;
  return row;
}

}  // namespace mrta::bench
