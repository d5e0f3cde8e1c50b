// What the MJCF loader's files share (mjcf_document.cc, mjcf_mujoco3.cc): small helpers
// over tinyxml2 elements, and the MuJoCo 3 rewrite. Not for other layers' use.
#pragma once

#include <tinyxml2.h>

#include <array>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <string>

#include "model/mjcf_document.h"

namespace mmc::model::mjcf {

// Where an element came from, "file:line"; stripped before MuJoCo sees the text.
inline constexpr const char* kSourceAttr = "mmc_source";

inline std::string Attr(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

// Calls f on e and every element below it, parents first.
template <class F>
void ForEach(tinyxml2::XMLElement* e, F&& f) {
  f(e);
  for (tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) ForEach(c, f);
}

// Each MuJoCo 3 rewrite is announced once per file and process, with the place of its first
// occurrence: a run loads its robot more than once (the controller's model, the plant's,
// the robot it is scaled from).
inline void NoteOnce(const std::string& file, const std::string& where, const std::string& what) {
  static std::mutex mutex;
  static std::set<std::string> seen;
  const std::lock_guard<std::mutex> lock(mutex);
  if (seen.insert(file + "\n" + what).second) std::cerr << "note: " << where << ": " << what << "\n";
}

// "file:line: <tag name="...">"
inline std::string Describe(const tinyxml2::XMLElement* e) {
  std::string w = Attr(e, kSourceAttr);
  w += ": <" + std::string(e->Name());
  const std::string name = Attr(e, "name");
  if (!name.empty()) w += " name=\"" + name + "\"";
  return w + ">";
}

// Rewrites MuJoCo 3 syntax below `root` into 2.2.2's, each kind noted once on stderr. A
// joint's actuatorfrcrange (which 2.2.2 has no field for) goes to `joint_force_ranges`, by
// joint name, as the compiler would resolve it.
void RewriteMuJoCo3(tinyxml2::XMLDocument* doc, tinyxml2::XMLElement* root, const std::string& path,
                    std::map<std::string, std::array<double, 2>>* joint_force_ranges, Problems* problems);

}  // namespace mmc::model::mjcf
