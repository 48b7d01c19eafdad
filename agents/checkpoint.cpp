// Agent::save, Agent::load and load_agent: the format of agents/checkpoint.hpp.
#include "agents/checkpoint.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "agents/parameter_budget.hpp"
#include "agents/registry.hpp"
#include "env/atomic_file.hpp"
#include "env/error.hpp"
#include "env/json_file.hpp"

namespace mrta {

namespace {

constexpr std::string_view magic = "MRTAAGNT";
constexpr std::uint32_t format_version = 1;
constexpr std::size_t prefix_bytes = 8 + 4 + 8;  // magic, version, header length

struct ParamShape {
  std::string name;
  Eigen::Index rows = 0, cols = 0;
};

struct Header {
  std::string agent;
  AgentDims dims;
  AgentOptions options;
  std::vector<ParamShape> params;
  // Absent in checkpoints from before feature layouts: those read x, y and no robot tokens.
  std::optional<std::vector<std::string>> waypoint_features, robot_features;
  std::optional<TrainedFor> trained;
};

std::vector<std::string> names_of(std::span<const std::string_view> names) { return {names.begin(), names.end()}; }

// The feature names an agent reads, as its checkpoint records them.
std::vector<std::string> waypoint_names(const Agent& agent) { return names_of(feature_names(agent.waypoint_layout())); }
std::vector<std::string> robot_names(const Agent& agent) {
  return agent.dims().robot_features > 0 ? names_of(robot_feature_names()) : std::vector<std::string>{};
}

void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

std::uint64_t get_le(const char* in, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value |= std::uint64_t{static_cast<unsigned char>(in[i])} << (8 * i);
  return value;
}

// An open checkpoint: checked prefix and parsed header; the values are read on demand.
class CheckpointReader {
 public:
  explicit CheckpointReader(const std::filesystem::path& path) : path_(path) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) fail("no such file");
    if (std::filesystem::is_directory(path, error)) fail("is a folder, not a checkpoint");
    in_.open(path, std::ios::binary);
    const auto size = std::filesystem::file_size(path, error);
    if (!in_ || error) fail("cannot read file");
    size_ = size;
    if (size_ == 0) fail("empty file, not an mrta agent checkpoint");
    char prefix[prefix_bytes];
    const std::size_t head = std::min<std::uint64_t>(size_, prefix_bytes);
    if (!read(prefix, head)) fail("cannot read file");
    if (std::string_view(prefix, std::min(head, magic.size())) != magic.substr(0, std::min(head, magic.size())))
      fail("not an mrta agent checkpoint (no \"MRTAAGNT\" magic)");
    if (head < prefix_bytes) fail("truncated: " + std::to_string(size_) + " bytes, shorter than the checkpoint prefix");
    const auto version = get_le(prefix + 8, 4);
    if (version != format_version)
      fail("checkpoint format version " + std::to_string(version) + ", this build reads version " +
           std::to_string(format_version));
    const auto header_bytes = get_le(prefix + 12, 8);
    if (header_bytes > size_ - prefix_bytes)
      fail("truncated: header of " + std::to_string(header_bytes) + " bytes, file has " +
           std::to_string(size_ - prefix_bytes) + " after the prefix");
    std::string text(header_bytes, '\0');
    if (!read(text.data(), header_bytes)) fail("cannot read the checkpoint header");
    parse_header(text);
    data_bytes_ = size_ - prefix_bytes - header_bytes;
    // The header's shapes must account for the file's values exactly, before anything is built from it.
    std::uint64_t values = 0;  // stops growing once past the file's, so it cannot overflow
    for (const ParamShape& p : header_.params)
      if (values <= data_bytes_ / 8) values += static_cast<std::uint64_t>(p.rows * p.cols);
    if (data_bytes_ != values * 8)
      fail((data_bytes_ < values * 8 ? "truncated: " : "corrupt: ") + std::to_string(data_bytes_) +
           " bytes of parameter values, the header's parameters need " + std::to_string(values * 8));
  }

  // The parameter values the file holds: the most an agent built from its header may allocate.
  std::uint64_t value_count() const { return data_bytes_ / 8; }

  const Header& header() const { return header_; }

  [[noreturn]] void fail(const std::string& why) const { throw Error(path_.string() + ": " + why); }

  // Checks the file against the agent, then reads every value before touching
  // the agent, so a bad file leaves it unchanged.
  void load_into(Agent& agent) {
    if (header_.agent != agent.name())
      fail("checkpoint holds agent '" + header_.agent + "', not '" + agent.name() + "'");
    if (header_.waypoint_features && *header_.waypoint_features != waypoint_names(agent))
      fail("checkpoint reads waypoint features [" + join(*header_.waypoint_features) + "], this agent [" +
           join(waypoint_names(agent)) + "]");
    if (header_.robot_features && *header_.robot_features != robot_names(agent))
      fail("checkpoint reads robot features [" + join(*header_.robot_features) + "], this agent [" +
           join(robot_names(agent)) + "]");
    if (header_.dims.features != agent.dims().features || header_.dims.robots != agent.dims().robots)
      fail("checkpoint is for features=" + std::to_string(header_.dims.features) +
           ", robots=" + std::to_string(header_.dims.robots) + "; this agent has features=" +
           std::to_string(agent.dims().features) + ", robots=" + std::to_string(agent.dims().robots));
    const auto params = agent.parameters();
    if (header_.params.size() != params.size())
      fail("checkpoint has " + std::to_string(header_.params.size()) + " parameters, this agent " +
           std::to_string(params.size()));
    std::uint64_t values = 0;
    for (std::size_t i = 0; i < params.size(); ++i) {
      const ParamShape& file = header_.params[i];
      const RowMatrix& mine = *params[i].value;
      if (file.name != params[i].name)
        fail("parameter " + std::to_string(i) + " is " + file.name + " in the checkpoint, " + params[i].name +
             " in this agent");
      if (file.rows != mine.rows() || file.cols != mine.cols())
        fail("parameter " + file.name + " is " + dims(file.rows, file.cols) + " in the checkpoint, " +
             dims(mine.rows(), mine.cols()) + " in this agent");
      values += static_cast<std::uint64_t>(mine.size());
    }
    if (data_bytes_ != values * 8)
      fail((data_bytes_ < values * 8 ? "truncated: " : "corrupt: ") + std::to_string(data_bytes_) +
           " bytes of parameter values, expected " + std::to_string(values * 8));
    std::vector<char> raw(data_bytes_);
    if (!read(raw.data(), raw.size())) fail("cannot read the parameter values");
    std::vector<double> decoded(values);
    for (std::size_t j = 0; j < decoded.size(); ++j) decoded[j] = std::bit_cast<double>(get_le(&raw[8 * j], 8));
    std::size_t offset = 0;
    for (const ParamRef& p : params) {
      for (Eigen::Index j = 0; j < p.value->size(); ++j)
        if (!std::isfinite(decoded[offset + static_cast<std::size_t>(j)])) fail("parameter " + p.name + " is not finite");
      offset += static_cast<std::size_t>(p.value->size());
    }
    offset = 0;
    for (const ParamRef& p : params) {
      std::memcpy(p.value->data(), decoded.data() + offset, sizeof(double) * static_cast<std::size_t>(p.value->size()));
      offset += static_cast<std::size_t>(p.value->size());
    }
  }

 private:
  static std::string join(const std::vector<std::string>& names) {
    std::string text;
    for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
    return text;
  }

  static std::string dims(Eigen::Index rows, Eigen::Index cols) {
    return std::to_string(rows) + "×" + std::to_string(cols);
  }

  bool read(char* out, std::size_t bytes) {
    return static_cast<bool>(in_.read(out, static_cast<std::streamsize>(bytes)));
  }

  void parse_header(const std::string& text) {
    try {
      const auto j = parse_json_text(text, path_.string() + ": bad checkpoint header");
      header_.agent = j.at("agent").get<std::string>();
      header_.dims.features = j.at("features").get<int>();
      header_.dims.robots = j.at("robots").get<int>();
      header_.options = j.at("options").get<AgentOptions>();
      for (const auto& p : j.at("parameters")) {
        // Each side at most 2^31, so rows·cols and their sum cannot overflow.
        const auto rows = p.at("rows").get<std::int64_t>(), cols = p.at("cols").get<std::int64_t>();
        constexpr std::int64_t side = std::int64_t{1} << 31;
        if (rows < 0 || cols < 0 || rows > side || cols > side)
          fail("bad checkpoint header: a parameter of " + std::to_string(rows) + "×" + std::to_string(cols));
        header_.params.push_back({p.at("name").get<std::string>(), rows, cols});
      }
      if (j.contains("waypoint_features")) header_.waypoint_features = j["waypoint_features"].get<std::vector<std::string>>();
      if (j.contains("robot_features")) header_.robot_features = j["robot_features"].get<std::vector<std::string>>();
      if (j.contains("trained")) header_.trained = trained_for_from_json(j["trained"], path_.string());
    } catch (const nlohmann::json::exception& e) {
      fail(std::string("bad checkpoint header: ") + e.what());
    }
  }

  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::uint64_t data_bytes_ = 0;
  Header header_;
};

}  // namespace

void Agent::save(const std::filesystem::path& path) const {
  nlohmann::json header = {{"agent", name_},
                           {"features", dims_.features},
                           {"robots", dims_.robots},
                           {"options", options_},
                           {"waypoint_features", waypoint_names(*this)},
                           {"robot_features", robot_names(*this)},
                           {"parameters", nlohmann::json::array()}};
  if (trained_for_) header["trained"] = to_json(*trained_for_);
  for (const ParamRef& p : params_)
    header["parameters"].push_back({{"name", p.name}, {"rows", p.value->rows()}, {"cols", p.value->cols()}});
  const std::string text = header.dump();
  std::string out(magic);
  put_le(out, format_version, 4);
  put_le(out, text.size(), 8);
  out += text;
  out.reserve(out.size() + 8 * parameter_count());
  for (const ParamRef& p : params_)
    for (Eigen::Index j = 0; j < p.value->size(); ++j) put_le(out, std::bit_cast<std::uint64_t>(p.value->data()[j]), 8);
  write_file_atomically(path, out);
}

void Agent::load(const std::filesystem::path& path) { CheckpointReader(path).load_into(*this); }

std::unique_ptr<Agent> load_agent(const std::filesystem::path& path) {
  CheckpointReader reader(path);
  std::unique_ptr<Agent> agent;
  try {
    const Header& h = reader.header();
    // Options such as hidden=4096 may ask for more than the file holds: refused before allocating.
    const ParameterBudget budget(reader.value_count(), "the header's options build an agent with more parameters than "
                                                       "the file's " + std::to_string(reader.value_count()) + " values");
    // An option the header lacks was added after the file was written: the file means its legacy value.
    agent = make_agent(h.agent, h.dims, with_legacy_values(agent_spec(h.agent).options, h.options));
  } catch (const Error& e) {
    reader.fail(e.what());
  }
  reader.load_into(*agent);
  agent->set_trained_for(reader.header().trained);
  return agent;
}

}  // namespace mrta
