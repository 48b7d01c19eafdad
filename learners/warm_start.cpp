#include "learners/warm_start.hpp"

#include <fmt/format.h>

#include <map>
#include <vector>

#include "env/error.hpp"

namespace mrta {

namespace {
std::string shape(const RowMatrix& m) { return fmt::format("{}×{}", m.rows(), m.cols()); }
}  // namespace

WarmStartCounts warm_start(Agent& agent, Agent& source, const std::string& source_name) {
  if (source.name() != agent.name())
    throw Error(fmt::format("--init-from {}: weights of agent '{}', not '{}'", source_name, source.name(), agent.name()));
  std::map<std::string, const RowMatrix*> theirs;
  for (const ParamRef& p : source.parameters()) theirs[p.name] = p.value;
  // Every check before the first write, so a misfit leaves the agent as it was.
  WarmStartCounts counts;
  std::vector<std::pair<RowMatrix*, const RowMatrix*>> plan;
  for (const ParamRef& p : agent.parameters()) {
    const auto it = theirs.find(p.name);
    if (it == theirs.end()) {
      ++counts.fresh;
      continue;
    }
    const RowMatrix& from = *it->second;
    if (from.cols() != p.value->cols() || from.rows() > p.value->rows())
      throw Error(fmt::format("--init-from {}: parameter {} is {} there and {} here", source_name, p.name, shape(from),
                              shape(*p.value)));
    ++(from.rows() == p.value->rows() ? counts.copied : counts.grown);
    plan.emplace_back(p.value, &from);
    theirs.erase(it);
  }
  if (!theirs.empty())
    throw Error(fmt::format("--init-from {}: parameter {} has no place in this agent (other agent options?)",
                            source_name, theirs.begin()->first));
  for (auto [to, from] : plan) {
    to->topRows(from->rows()) = *from;
    to->bottomRows(to->rows() - from->rows()).setZero();
  }
  return counts;
}

AgentOptions warm_start_options(const std::string& agent, const AgentOptions& given, const Agent& source) {
  if (source.name() != agent) return given;
  AgentOptions options = source.options();
  for (const auto& [key, value] : given) options[key] = value;
  return options;
}

}  // namespace mrta
