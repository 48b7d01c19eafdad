#include "learners/train_def.hpp"

#include "env/error.hpp"

namespace mrta {

TrainDepot parse_train_depot(std::string_view name) {
  if (name == "none") return TrainDepot::none;
  if (name == "first") return TrainDepot::first;
  throw Error("unknown --depot '" + std::string(name) + "' for training (known: none, first: waypoint 0 of every instance)");
}

TrainStarts parse_train_starts(std::string_view name) {
  if (name == "none") return TrainStarts::none;
  if (name == "random") return TrainStarts::random;
  throw Error("unknown --starts '" + std::string(name) + "' for training (known: none, random: K docks per instance)");
}

}  // namespace mrta
