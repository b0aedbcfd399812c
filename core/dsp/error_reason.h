#pragma once
// The reason of an error message alone, for the operator of the GUI: core's messages start
// with where they come from ("alignRecords(): ", "Equaliser::update(): ", "SessionWriter: ")
// for the command line and the logs; the GUI tells what was wrong with what they did.
#include <cctype>
#include <string>

namespace rb {

inline std::string reasonOnly(const std::string& message) {
  const auto colon = message.find(": ");
  if (colon == std::string::npos || colon == 0) return message;
  const std::string head = message.substr(0, colon);
  const bool call = head.size() > 2 && head.compare(head.size() - 2, 2, "()") == 0;
  const std::string name = call ? head.substr(0, head.size() - 2) : head;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != ':') return message;
  // A bare word is a location only when it is a class name in CamelCase ("SessionWriter"), not
  // a word of a sentence ("Note: ").
  const auto camel = [&] {
    if (!std::isupper(static_cast<unsigned char>(name.front()))) return false;
    for (std::size_t i = 1; i < name.size(); ++i)
      if (std::isupper(static_cast<unsigned char>(name[i])) || name[i] == ':') return true;
    return false;
  };
  if (!call && !camel()) return message;
  return message.substr(colon + 2);
}

}  // namespace rb
