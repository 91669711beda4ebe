#include "world/service/swarm_relay.h"

namespace plume::world {

namespace msg = plume_msgs::msg;

std::optional<std::string> SwarmRelay::on_lcdp(const std::string& id, const msg::LcdpEvent& e) {
  Shared& v = vehicles_[id];
  if (v.gone) return std::nullopt;
  const std::size_t next = v.lcdps.size();
  if (e.index() < next) return std::nullopt;  // a repeat
  if (e.index() > next) {
    return "LcdpEvent.index = " + std::to_string(e.index()) + ": expected " + std::to_string(next) +
           " (indices count 0, 1, 2, ... without a gap)";
  }
  v.lcdps.push_back(e);
  return std::nullopt;
}

void SwarmRelay::on_declaration(const std::string& id, const msg::SourceDeclaration& d) {
  Shared& v = vehicles_[id];
  if (!v.gone) v.declarations.push_back(d);
}

std::optional<std::string> SwarmRelay::on_counts(const std::string& id, std::uint32_t lcdps, std::uint32_t declarations) {
  Shared& v = vehicles_[id];
  if (lcdps < v.lcdps_counted) {
    return "VehicleState.lcdps_published = " + std::to_string(lcdps) + ": below the " +
           std::to_string(v.lcdps_counted) + " it counted before";
  }
  if (declarations < v.declarations_counted) {
    return "VehicleState.declarations_published = " + std::to_string(declarations) + ": below the " +
           std::to_string(v.declarations_counted) + " it counted before";
  }
  v.lcdps_counted = lcdps;
  v.declarations_counted = declarations;
  return std::nullopt;
}

bool SwarmRelay::complete(const std::string& id) const {
  const auto it = vehicles_.find(id);
  if (it == vehicles_.end()) return true;
  const Shared& v = it->second;
  return v.gone || (v.lcdps.size() >= v.lcdps_counted && v.declarations.size() >= v.declarations_counted);
}

std::string SwarmRelay::missing(const std::string& id) const {
  const auto it = vehicles_.find(id);
  if (it == vehicles_.end()) return "nothing missing";
  const Shared& v = it->second;
  return "its VehicleState counted " + std::to_string(v.lcdps_counted) + " LcdpEvents and " +
         std::to_string(v.declarations_counted) + " SourceDeclarations; " + std::to_string(v.lcdps.size()) + " and " +
         std::to_string(v.declarations.size()) + " arrived";
}

void SwarmRelay::forget(const std::string& id) { vehicles_[id].gone = true; }

void SwarmRelay::forward(std::vector<msg::LcdpEvent>& lcdps, std::vector<msg::SourceDeclaration>& declarations) {
  lcdps.clear();
  declarations.clear();
  for (auto& [id, v] : vehicles_) {
    if (v.gone) continue;
    for (; v.lcdps_forwarded < v.lcdps.size() && lcdps.size() < kMaxPerReading; ++v.lcdps_forwarded) {
      lcdps.push_back(v.lcdps[v.lcdps_forwarded]);
    }
    for (; v.declarations_forwarded < v.declarations.size() && declarations.size() < kMaxPerReading;
         ++v.declarations_forwarded) {
      declarations.push_back(v.declarations[v.declarations_forwarded]);
    }
  }
}

}  // namespace plume::world
