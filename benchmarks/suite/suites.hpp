// The benchmark suites of `mrta bench`, each a list of table rows:
//   paper          Tables I-III: kroA100, kroA150, kroB150, kroA200 x K = 3, 4, 5, min-sum,
//                  free depots, real distances; every allocator and agent, each also
//                  +refine, next to search's best, the paper's CPLEX, "Ours" and MoE values;
//                  then Table II's timing (uniform N=35, K=5 and N=15, K=3).
//   generalisation agents trained at N=50 and N=100 at N = 50, 100, 150, 300 (Fig. 4)
//                  against kmeans and search on the same seeded instances.
//   minmax         min-max mTSP, shared depot at node 1: eil51, berlin52 x K = 2, 3, 5, 7
//                  next to the best-known and published values; depot-free max on the
//                  paper's instances.
//   classic        min-sum mTSP, shared depot at node 1, TSPLIB rounded distances, the
//                  paper's instances x K = 3, 5, next to LKH-3.
//   dan            DAN's test set (benchmarks/suite/dan_test_set.hpp): min-max from the
//                  shared depot (waypoint 0), closed tours, real distances in the unit
//                  square; n = 50, 100, 200 x DAN Table 1's robot counts; every allocator
//                  but exact-mtsp (16 waypoints at most), each also +refine; `search`; the
//                  min-max depot models and --agent specs of the cell's K greedy, best of
//                  64 samples and greedy +refine; DAN Table 1's rows. A repetition is one
//                  test instance (seeded with its index), so the suite takes --instances.
//   shift          min-max from a shared depot on the instance families of
//                  benchmarks/suite/shift_families.hpp (N = 100) x K = 2, 5, 10: kmeans alone and
//                  +refine, the min-max depot models as in dan, and search; each row's reference
//                  is kmeans' mean in its cell.
// --quick keeps one or two cells per suite (dan: every cell, 2 instances; shift: uniform and ring, K = 5), two
// repetitions and tiny search budgets: a smoke test of the whole path in seconds, not a result.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "benchmarks/suite/bench_table.hpp"
#include "distributed/communicator.hpp"
#include "learners/progress.hpp"
#include "solvers/mtsp_search.hpp"

namespace mrta::bench {

struct SuiteDef {
  int repetitions = 0;                 // 0: the suite's default (paper, minmax, classic 65; generalisation, shift 20);
                                       // dan: must stay 0
  int instances = 0;                   // dan only: the first N of DAN's 500 test instances (0: all)
  std::vector<std::pair<int, int>> cells;  // dan only: the (n, m) cells of Table 1 to run (empty: all six)
  std::filesystem::path tsplib;        // folder with the .tsp files
  std::vector<std::string> agents;     // --agent specs, added to the shipped models
  bool shipped = true;                 // the shipped moe models whose K (and N) fit the cell
  bool force = false;                  // also the agents whose training record rules a cell out, labelled so
  bool quick = false;
  SearchBudget refine{20, 0.0};        // budget of each +refine row's search (default_refine)
  SearchBudget search{1000, 0.0};      // budget of each run of the search reference
  int search_runs = 3;                 // seeded runs of the search reference; its best is the bar
  int threads = 0;                     // 0: all cores
};

inline const std::vector<std::string> suite_names = {"paper", "generalisation", "minmax", "classic", "dan", "shift"};

// The +refine budget a suite uses unless told otherwise: "20" rounds, or for
// dan and shift "50ms", the time budget learned solvers are compared at.
std::string default_refine(const std::string& suite);

// What a suite's table leaves out or counts differently, for the head of its
// Markdown file; empty when nothing needs saying.
std::string suite_notes(const std::string& suite);

// Runs suite `name` (unknown: mrta::Error listing suite_names). A missing
// TSPLIB file is an mrta::Error naming it. Progress with an ETA goes to stderr
// unless quiet. Collective over `job`: every method's repetitions are split
// over its ranks, and every rank returns the same rows (but for times).
std::vector<BenchRow> run_suite(const std::string& name, const SuiteDef& def, bool quiet,
                                distributed::Communicator& job = distributed::solo());

}  // namespace mrta::bench
