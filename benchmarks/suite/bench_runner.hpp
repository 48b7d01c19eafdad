// Measures one method on one benchmark cell over repetitions, on a pool of
// threads with results in repetition order, so a table does not depend on
// the thread count (times do, a little: Table II's timings run on one thread).
//
// A repetition r is solve() of the cell's instance r (the same instance every
// time for a fixed cell) with seed r: for a baseline one seeded run; for an
// agent one sample of its policy (seed r), its greedy allocation, or the best
// of `samples` policy samples; `search` and `+refine` rows take their budget
// from the method. Spread over a job's ranks, the repetitions are split
// between them and the table is the same but for its times.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "benchmarks/suite/bench_table.hpp"
#include "distributed/communicator.hpp"
#include "env/instance.hpp"
#include "env/parallel.hpp"
#include "solvers/solve.hpp"

namespace mrta::bench {

struct Method {
  std::string label;                   // the row's method column
  std::string allocator;               // a registered allocator, or empty for an agent
  std::string agent;                   // agent spec: checkpoint, run folder or shipped model name
  bool sample = true;                  // agent: each repetition one policy sample; false: greedy
  int samples = 0;                     // agent, sample false: > 1 = best of this many samples (SolveDef::samples)
  int augment = 1;                     // agent: views of the unit square (1 or 8), `samples` candidates each
  bool force = false;                  // agent: run although its training record rules the cell out
  std::optional<SearchBudget> refine;  // then route-to-route search with this budget
  SearchBudget search{1000, 0.0};      // allocator "search": its own budget
};

inline Method allocator_method(std::string label, std::string allocator) {
  Method m;
  m.label = std::move(label);
  m.allocator = std::move(allocator);
  return m;
}
inline Method agent_method(std::string label, std::string spec, bool sample) {
  Method m;
  m.label = std::move(label);
  m.agent = std::move(spec);
  m.sample = sample;
  return m;
}

// What is solved: an instance per repetition (one fixed instance, or a seeded
// generated one per repetition, or a test set's instance r) under one problem and metric.
struct Cell {
  std::string suite, name;             // name: the instance column ("kroA100", "uniform N=50")
  std::function<Instance(int repetition)> instance;
  bool fixed = true;                   // the same instance for every repetition
  int waypoints = 0;
  ProblemDef problem;
  Metric metric = Metric::euclidean;
};

// Solutions of `repetitions` repetitions, in order. Bad method or cell: mrta::Error.
// Collective over `job`: each rank solves its contiguous share of the
// repetitions (distributed/share.hpp) and every rank gets all of them.
std::vector<SolutionSummary> run_method(const Cell& cell, const Method& method, int repetitions, WorkerPool& pool,
                                        distributed::Communicator& job = distributed::solo());

// run_method summarised into a row of the table.
BenchRow measure(const Cell& cell, const Method& method, int repetitions, WorkerPool& pool,
                 distributed::Communicator& job = distributed::solo());

// A row quoting a published value for the cell.
BenchRow published_row(const Cell& cell, const std::string& method, double cost);

}  // namespace mrta::bench
