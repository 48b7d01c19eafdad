// `mrta bench paper|generalisation|minmax|classic|dan|shift [--repetitions R] [--instances N] [--cells NxM,...]
//   [--tsplib DIR] [--agent SPEC]... [--no-shipped] [--force] [--quick] [--refine BUDGET]
//   [--search-budget BUDGET] [--search-runs N] [--threads T] [--out DIR] [--quiet]`
// Prints the suite's Markdown table and writes DIR/<suite>.csv, DIR/<suite>.md
// (headed by the command, the date, the machine and the build) and
// DIR/<suite>.svg, the table as a bar chart of % above search (`mrta plot bench`).
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <thread>

#include "benchmarks/suite/dan_test_set.hpp"
#include "benchmarks/suite/suites.hpp"
#include "cli/bench_table.hpp"
#include "cli/commands.hpp"
#include "cli/config_file.hpp"
#include "distributed/job.hpp"
#include "distributed/same_job.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"

namespace mrta::cli {

namespace {

struct BenchArgs {
  std::string suite;
  int repetitions = 0;
  int instances = 0;  // dan
  std::vector<std::string> cells;  // dan: "NxM"
  std::string tsplib;
  std::vector<std::string> agents;
  bool no_shipped = false;
  bool force = false;
  bool quick = false;
  std::string refine;  // empty: the suite's default_refine
  std::string search_budget = "1000";
  int search_runs = 3;
  int threads = 0;
  std::string out = "bench-results";
  std::string config;
  bool quiet = false;
};

std::filesystem::path tsplib_dir(const BenchArgs& args) {
  if (!args.tsplib.empty()) return args.tsplib;
  if (const char* data = std::getenv("MRTA_DATA"); data && *data) return std::filesystem::path(data) / "tsplib";
  return std::filesystem::path(MRTA_DEFAULT_DATA_DIR) / "tsplib";
}

std::string cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.starts_with("model name"))
      if (const auto colon = line.find(':'); colon != std::string::npos) return line.substr(colon + 2);
  return "unknown CPU";
}

// The command as it could be typed again: every setting, defaults included.
std::string command_line(const BenchArgs& args) {
  // dan counts test instances where the other suites count repetitions.
  const std::string count = args.suite == "dan"
                                ? fmt::format("--instances {}", args.instances ? args.instances : bench::dan_test_size)
                                : fmt::format("--repetitions {}", args.repetitions);
  std::string line = fmt::format("mrta bench {} {} --refine {} --search-budget {} --search-runs {}", args.suite,
                                 count, args.refine, args.search_budget, args.search_runs);
  if (!args.cells.empty()) line += " --cells " + fmt::format("{}", fmt::join(args.cells, ","));
  for (const auto& agent : args.agents) line += " --agent " + agent;
  if (args.no_shipped) line += " --no-shipped";
  if (args.force) line += " --force";
  if (args.quick) line += " --quick";
  return line;
}

std::string provenance(const BenchArgs& args, int ranks, int threads) {
  const std::string notes = bench::suite_notes(args.suite).empty() ? "" : bench::suite_notes(args.suite) + "\n\n";
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  return fmt::format(
      "# mrta bench {}\n\n"
      "- command: `{}`{}\n- date: {:%Y-%m-%d %H:%M} UTC\n- machine: {}, {} hardware threads\n"
      "- build: GCC {}, -march={}{}\n\n"
      "Costs in the instance's distance units; time is one allocate-and-plan (with refine: and the search). "
      "Route sizes are per robot, largest tour first. *Italic* rows are quoted from the literature.\n\n{}",
      args.suite, command_line(args), args.quick ? " (quick: a smoke test, not a result)" : "", fmt::gmtime(now),
      cpu_model(), std::thread::hardware_concurrency(), __VERSION__, MRTA_BUILD_ARCH,
      ranks > 1 ? fmt::format("\n- ranks: {} MPI ranks of {} threads each (times are per rank)", ranks, threads) : "", notes);
}

// "200x20" -> (200, 20); anything else: mrta::Error naming it.
std::pair<int, int> parse_dan_cell(const std::string& text) {
  const auto x = text.find('x');
  try {
    if (x != std::string::npos) {
      std::size_t used_n = 0, used_m = 0;
      const int n = std::stoi(text.substr(0, x), &used_n);
      const int m = std::stoi(text.substr(x + 1), &used_m);
      if (used_n == x && used_m == text.size() - x - 1) return {n, m};
    }
  } catch (const std::exception&) {
    // falls through to the error below
  }
  throw Error("bench dan: --cells '" + text + "': expected n x m, e.g. 200x20");
}

}  // namespace

void add_bench(CLI::App& app, distributed::Communicator& job) {
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = app.add_subcommand("bench", "Run a benchmark suite and write its table (Markdown, CSV)");
  cmd->add_option("suite", args->suite, "paper, generalisation, minmax, classic, dan or shift")->required();
  cmd->add_option("--repetitions", args->repetitions,
                  "Seeds per baseline and policy samples per agent (0: the suite's default, 65 or 20; not for dan)")
      ->capture_default_str();
  cmd->add_option("--instances", args->instances, "dan: the first N of DAN's 500 test instances (0: all 500)")
      ->capture_default_str();
  cmd->add_option("--cells", args->cells, "dan: only these cells of DAN's Table 1, n x m (e.g. 50x5,200x20)")
      ->delimiter(',');
  cmd->add_option("--tsplib", args->tsplib, "Folder of the TSPLIB .tsp files (default: $MRTA_DATA/tsplib)");
  cmd->add_option("--agent", args->agents, "Also measure this agent (checkpoint, run folder, shipped name); repeatable");
  cmd->add_flag("--no-shipped", args->no_shipped, "Leave out the shipped models");
  cmd->add_flag("--force", args->force,
                "Also run agents on cells their training record rules out (rows marked [outside training])");
  cmd->add_flag("--quick", args->quick,
                "One or two cells (dan: every cell, 2 instances), 2 repetitions, tiny budgets: a smoke test");
  cmd->add_option("--refine", args->refine,
                  "Search budget of each +refine row: rounds or time (default 20; dan and shift 50ms)");
  cmd->add_option("--search-budget", args->search_budget, "Budget of each run of the search reference")
      ->capture_default_str();
  cmd->add_option("--search-runs", args->search_runs, "Seeded runs of the search reference per cell; the best counts")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--threads", args->threads, "Threads for the repetitions, 0 = all cores (results do not depend on it)")
      ->capture_default_str();
  cmd->add_option("--out", args->out, "Folder for <suite>.csv and <suite>.md")->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
  add_config_option(*cmd, args->config);

  cmd->callback([args, cmd, &job] {
    apply_config_file(*cmd, args->config);
    if (args->refine.empty()) args->refine = bench::default_refine(args->suite);
    bench::SuiteDef def;
    def.repetitions = args->repetitions;
    def.instances = args->instances;
    for (const auto& cell : args->cells) def.cells.push_back(parse_dan_cell(cell));
    def.tsplib = tsplib_dir(*args);
    def.agents = args->agents;
    def.shipped = !args->no_shipped;
    def.force = args->force;
    def.quick = args->quick;
    def.threads = args->threads == 0 ? distributed::threads_per_rank() : args->threads;
    def.search_runs = args->search_runs;
    if (args->quick) {
      def.refine = {2, 0.0};
      def.search = {10, 0.0};
    } else {
      def.refine = parse_search_budget(args->refine);
      def.search = parse_search_budget(args->search_budget);
    }
    if (def.repetitions < 0) throw Error("bench: --repetitions must be 0 (the default) or more");
    if (job.size() > 1) {
      // The ranks must run one suite with one build; the threads per rank may differ.
      std::string description = "build " + distributed::build_fingerprint() + "\n" + command_line(*args) + "\n" +
                                "tsplib " + def.tsplib.string() + "\n";
      for (const auto& agent : def.agents) description += "agent " + agent + "\n";
      distributed::check_same_job(job, "bench settings", description);
    }
    const auto rows = bench::run_suite(args->suite, def, args->quiet || job.rank() != 0, job);
    if (job.rank() != 0) return;  // rank 0 writes the tables
    const std::string table = bench::bench_markdown(rows);
    const std::filesystem::path out(args->out);
    create_folder(out);
    const auto csv = out / (args->suite + ".csv");
    write_file_atomically(csv, bench::bench_csv(rows));
    write_file_atomically(out / (args->suite + ".md"), provenance(*args, job.size(), def.threads) + table);
    plots::BarChart chart = bench_chart(csv, BenchView::gap);
    chart.title = bench_chart_title("mrta bench " + args->suite, chart);
    write_file_atomically(out / (args->suite + ".svg"), plots::bar_chart_svg(chart));
    std::cout << table;
  });
}

}  // namespace mrta::cli
