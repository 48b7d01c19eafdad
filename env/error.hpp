// The one exception type of mrta. Its message names the input and what is
// wrong ("kroA100.tsp line 7: expected 3 fields, got 2"); the CLI prints it
// and exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace mrta {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace mrta
