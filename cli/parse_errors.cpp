#include "cli/parse_errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace mrta::cli {

namespace {
// Optimal string alignment distance: Levenshtein plus swaps of neighbours.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The subcommands from the top to the one being parsed when the error struck.
std::vector<CLI::App*> parsed_chain(CLI::App& app) {
  std::vector<CLI::App*> chain{&app};
  for (;;) {
    const auto subs = chain.back()->get_subcommands();
    if (subs.empty()) return chain;
    chain.push_back(subs.front());
  }
}

std::vector<std::string> option_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* option : app.get_options()) {
    for (const auto& name : option->get_lnames()) names.push_back("--" + name);
    for (const auto& name : option->get_snames()) names.push_back("-" + name);
  }
  return names;
}

std::vector<std::string> subcommand_names(CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) names.push_back(sub->get_name());
  return names;
}

// "a, b or c"
std::string one_of(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

std::string suggestion(std::string_view typed, const std::vector<std::string>& names) {
  const auto near = closest_name(typed, names);
  return near ? fmt::format(" (did you mean {}?)", *near) : "";
}

// CLI11's range checks print both bounds, the upper one as 1.797...e308 in
// full for "no bound": "--samples: Value -1 not in range 0.000000 to 1797...".
// Said plainly: "--samples: -1 is below 0".
std::string plain_range(const std::string& text) {
  const auto value_at = text.find("Value "), range_at = text.find(" not in range ");
  if (value_at == std::string::npos || range_at == std::string::npos || range_at < value_at) return text;
  const auto to_at = text.find(" to ", range_at);
  if (to_at == std::string::npos) return text;
  const std::string value = text.substr(value_at + 6, range_at - value_at - 6);
  const std::string lo_text = text.substr(range_at + 14, to_at - range_at - 14);
  const auto hi_end = text.find(' ', to_at + 4);
  const std::string hi_text = text.substr(to_at + 4, hi_end == std::string::npos ? std::string::npos : hi_end - to_at - 4);
  double v = 0, lo = 0, hi = 0;
  try {
    v = std::stod(value), lo = std::stod(lo_text), hi = std::stod(hi_text);
  } catch (const std::exception&) {
    return text;  // not numbers after all: CLI11's words
  }
  std::string plain;
  if (hi < 1e300)
    plain = fmt::format("{} is outside {:g} to {:g}", value, lo, hi);
  else if (v < lo)
    plain = fmt::format("{} is below {:g}", value, lo);
  else  // PositiveNumber's lower bound is the smallest double, printed as 0.000000
    plain = fmt::format("{} is not above {:g}", value, lo);
  return text.substr(0, value_at) + plain + (hi_end == std::string::npos ? "" : text.substr(hi_end));
}

// CLI11's own sentence, starting in lower case as the rest of an mrta message does.
std::string sentence(const CLI::ParseError& error) {
  std::string text = plain_range(error.what());
  if (!text.empty() && std::isupper(static_cast<unsigned char>(text[0])) &&
      !(text.size() > 1 && std::isupper(static_cast<unsigned char>(text[1]))))
    text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}
}  // namespace

std::optional<std::string> closest_name(std::string_view typed, const std::vector<std::string>& names) {
  if (typed.empty()) return std::nullopt;
  std::optional<std::string> prefix_of;
  int prefixes = 0;
  for (const auto& name : names)
    if (name.size() > typed.size() && name.starts_with(typed) && typed.find_first_not_of('-') != std::string_view::npos) {
      prefix_of = name;
      ++prefixes;
    }
  if (prefixes == 1) return prefix_of;
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const auto& name : names) {
    const std::size_t d = edit_distance(typed, name);
    if (d == 0) continue;
    if (!best || d < best_distance) {
      best = name;
      best_distance = d;
    }
  }
  if (best && best_distance <= 2 && 3 * best_distance <= std::max(typed.size(), best->size())) return best;
  return std::nullopt;
}

std::string parse_error_message(CLI::App& app, const CLI::ParseError& error) {
  const std::vector<CLI::App*> chain = parsed_chain(app);
  CLI::App& deepest = *chain.back();
  std::string path;
  for (std::size_t i = 1; i < chain.size(); ++i) path += (path.empty() ? "" : " ") + chain[i]->get_name();
  const std::string help = fmt::format("; see `mrta{}{} --help`", path.empty() ? "" : " ", path);

  // What was not understood, anywhere along the chain, in the order typed.
  std::vector<std::string> extras;
  for (CLI::App* level : chain)
    for (const auto& extra : level->remaining(false)) extras.push_back(extra);
  const bool wants_subcommand = deepest.get_require_subcommand_min() > 0 && deepest.get_subcommands().empty();

  // A word not understood says more than what CLI11 checked first (a required
  // option is "missing" when it was mistyped): it leads.
  std::string problem;
  const auto option = std::find_if(extras.begin(), extras.end(), [](const std::string& e) { return e.starts_with("-"); });
  if (wants_subcommand && !extras.empty() && !extras.front().starts_with("-")) {
    problem = fmt::format("unknown subcommand '{}'{}", extras.front(), suggestion(extras.front(), subcommand_names(deepest)));
  } else if (option != extras.end()) {
    // "--robot=3": the name is what goes before the '='.
    const std::string name = option->substr(0, option->find('='));
    problem = fmt::format("unknown option {}{}", name, suggestion(name, option_names(deepest)));
  } else if (!extras.empty() && dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    problem = fmt::format("unexpected argument '{}'", extras.front());
  } else if (wants_subcommand && dynamic_cast<const CLI::RequiredError*>(&error) != nullptr) {
    problem = "a subcommand is required: " + one_of(subcommand_names(deepest));
  } else {
    problem = sentence(error);
  }
  return path.empty() ? problem + help : fmt::format("{}: {}{}", path, problem, help);
}

}  // namespace mrta::cli
