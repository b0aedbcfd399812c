#pragma once
// The one exception type of the numerical core: the message says where and why,
// in the style "alignRecords(): reference time is not increasing at sample 57".
#include <stdexcept>
#include <string>

namespace rb {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rb
