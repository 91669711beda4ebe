#include "components/sender_binding.h"

#include <cstdio>

namespace plume::components {

bool SenderBinding::bind(const std::string& name, const SampleOrigin& origin, const char* what) {
  const auto [it, inserted] = owners_.emplace(name, origin);
  if (inserted || it->second == origin) return true;
  refuse(name, origin, what);
  return false;
}

bool SenderBinding::admits(const std::string& name, const SampleOrigin& origin, const char* what) {
  const auto it = owners_.find(name);
  if (it != owners_.end() && it->second == origin) return true;
  refuse(name, origin, what);
  return false;
}

void SenderBinding::refuse(const std::string& name, const SampleOrigin& origin, const char* what) {
  ++refused_;
  const auto it = owners_.find(name);
  say_once(origin, "impersonation",
           std::string("ignoring ") + what + " for '" + name + "' from participant " + origin.text() +
               (it == owners_.end() ? ": no participant has announced that id"
                                    : ": '" + name + "' is participant " + it->second.text()) +
               " (said once per sender; every such sample is ignored)");
}

void SenderBinding::say_once(const SampleOrigin& origin, const std::string& kind, const std::string& message) {
  if (!said_.emplace(origin, kind).second) return;
  std::fprintf(stderr, "%s: %s\n", who_.c_str(), message.c_str());
}

}  // namespace plume::components
