// The structural pass over a URDF (TinyXML): line numbers, file order, tree checks.
#include "engine/robot/urdf_structure.h"

#include <tinyxml.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "engine/core/error.h"

namespace periskin::robot {
namespace fs = std::filesystem;

namespace {

std::string located(const fs::path& file, int line) {
  return core::location_prefix(file.string(), line);
}

// The numbers of an attribute ("1 2 3"), or nullopt when one is not a finite number.
std::optional<std::vector<double>> parse_numbers(const char* text) {
  std::vector<double> out;
  std::istringstream in(text ? text : "");
  std::string word;
  while (in >> word) {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || !std::isfinite(v)) return std::nullopt;
    out.push_back(v);
  }
  return out;
}

// Checks that attribute `name` of `e` holds `count` finite numbers, each > 0 when
// `positive` (>= 0 when `non_negative`).
void check_numbers(const fs::path& file, const TiXmlElement* e, const char* name, std::size_t count,
                   const std::string& what, bool positive, bool non_negative = false) {
  const char* text = e->Attribute(name);
  if (!text) return;  // urdfdom reports missing required attributes
  const auto values = parse_numbers(text);
  bool ok = values && values->size() == count;
  if (ok) {
    for (double v : *values) ok = ok && (!positive || v > 0) && (!non_negative || v >= 0);
  }
  if (!ok) {
    throw core::InputError(located(file, e->Row()) + what + ": <" + e->Value() + " " + name + "=\"" +
                           text + "\"> must be " + std::to_string(count) + " finite number" +
                           (count > 1 ? "s" : "") + (positive ? " > 0" : non_negative ? " >= 0" : ""));
  }
}

// The numeric content of a <link>: mass, inertia, geometry sizes, mesh scale.
void check_link_numbers(const fs::path& file, const TiXmlElement* link) {
  const std::string what = std::string("link '") + link->Attribute("name") + "'";
  if (const TiXmlElement* inertial = link->FirstChildElement("inertial")) {
    if (const TiXmlElement* mass = inertial->FirstChildElement("mass")) {
      check_numbers(file, mass, "value", 1, what, false, true);
    }
    if (const TiXmlElement* inertia = inertial->FirstChildElement("inertia")) {
      for (const char* a : {"ixx", "iyy", "izz"}) check_numbers(file, inertia, a, 1, what, false, true);
      for (const char* a : {"ixy", "ixz", "iyz"}) check_numbers(file, inertia, a, 1, what, false);
    }
  }
  for (const char* kind : {"visual", "collision"}) {
    for (const TiXmlElement* v = link->FirstChildElement(kind); v; v = v->NextSiblingElement(kind)) {
      const TiXmlElement* g = v->FirstChildElement("geometry");
      if (!g) continue;
      if (const TiXmlElement* b = g->FirstChildElement("box")) check_numbers(file, b, "size", 3, what, true);
      if (const TiXmlElement* c = g->FirstChildElement("cylinder")) {
        check_numbers(file, c, "radius", 1, what, true);
        check_numbers(file, c, "length", 1, what, true);
      }
      if (const TiXmlElement* sp = g->FirstChildElement("sphere")) check_numbers(file, sp, "radius", 1, what, true);
      if (const TiXmlElement* m = g->FirstChildElement("mesh")) check_numbers(file, m, "scale", 3, what, false);
    }
  }
}

// Structural pass: XML well-formedness, <robot> root, joint parents/children, one tree.
}  // namespace

UrdfStructure check_urdf_structure(const fs::path& file) {
  // Text that does not start with '<' is not XML at all (TinyXML calls it "empty").
  {
    std::ifstream in(file);
    std::string line;
    int row = 0;
    bool any_text = false;
    while (std::getline(in, line)) {
      ++row;
      const auto first = line.find_first_not_of(" \t\r\xEF\xBB\xBF");
      if (first == std::string::npos) continue;
      any_text = true;
      if (line[first] != '<') {
        throw core::InputError(located(file, row) + "not a URDF: not XML (expected '<', found '" +
                               line.substr(first, 20) + "')");
      }
      break;
    }
    if (!any_text) throw core::InputError(file.string() + ": not a URDF: the file is empty");
  }
  TiXmlDocument doc;
  if (!doc.LoadFile(file.string())) {
    throw core::InputError(located(file, doc.ErrorRow()) + "not a URDF: XML parse error: " +
                           doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot") {
    throw core::InputError(located(file, robot ? robot->Row() : 0) +
                           "not a URDF: the root element must be <robot>, found <" +
                           (robot ? robot->Value() : "") + ">");
  }
  UrdfStructure s;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (!name || !*name) throw core::InputError(located(file, e->Row()) + "<link> without a name");
    check_link_numbers(file, e);
    if (!s.link_lines.emplace(name, e->Row()).second) {
      throw core::InputError(located(file, e->Row()) + "link '" + name + "' defined twice (also line " +
                             std::to_string(s.link_lines[name]) + ")");
    }
  }
  std::map<std::string, const UrdfJointElement*> parent_of;  // child link -> joint
  std::set<std::string> joint_names;
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    UrdfJointElement j;
    j.line = e->Row();
    const char* name = e->Attribute("name");
    if (!name || !*name) throw core::InputError(located(file, j.line) + "<joint> without a name");
    j.name = name;
    if (!joint_names.insert(j.name).second) {
      throw core::InputError(located(file, j.line) + "joint '" + j.name + "' defined twice");
    }
    j.type = e->Attribute("type") ? e->Attribute("type") : "";
    const TiXmlElement* parent = e->FirstChildElement("parent");
    const TiXmlElement* child = e->FirstChildElement("child");
    if (!parent || !parent->Attribute("link")) {
      throw core::InputError(located(file, j.line) + "joint '" + j.name + "' has no <parent link=...>");
    }
    if (!child || !child->Attribute("link")) {
      throw core::InputError(located(file, j.line) + "joint '" + j.name + "' has no <child link=...>");
    }
    j.parent = parent->Attribute("link");
    j.child = child->Attribute("link");
    if (!s.link_lines.count(j.parent)) {
      throw core::InputError(located(file, j.line) + "joint '" + j.name + "': parent link '" +
                             j.parent + "' does not exist");
    }
    if (!s.link_lines.count(j.child)) {
      throw core::InputError(located(file, j.line) + "joint '" + j.name + "': child link '" +
                             j.child + "' does not exist");
    }
    if (j.parent == j.child) {
      throw core::InputError(located(file, j.line) + "kinematic loop: joint '" + j.name +
                             "' connects link '" + j.child + "' to itself");
    }
    s.joints.push_back(j);
  }
  for (const auto& j : s.joints) {
    auto [it, fresh] = parent_of.emplace(j.child, &j);
    if (!fresh) {
      throw core::InputError(located(file, j.line) + "kinematic loop: link '" + j.child +
                             "' is the child of joint '" + it->second->name + "' (line " +
                             std::to_string(it->second->line) + ") and of joint '" + j.name +
                             "' (a URDF must be a tree)");
    }
  }
  std::vector<std::string> roots;
  for (const auto& [name, line] : s.link_lines) {
    if (!parent_of.count(name)) roots.push_back(name);
  }
  if (roots.empty()) {
    throw core::InputError(file.string() + ": kinematic loop: every link is the child of a joint, "
                           "so there is no root link");
  }
  if (roots.size() > 1) {
    std::string list;
    for (const auto& r : roots) list += (list.empty() ? "'" : ", '") + r + "'";
    throw core::InputError(file.string() + ": several root links (" + list +
                           "): every link but one must be the child of a joint");
  }
  // With one root, links not reachable from it lie on a cycle.
  std::set<std::string> reached{roots.front()};
  std::vector<std::string> todo{roots.front()};
  while (!todo.empty()) {
    const std::string link = todo.back();
    todo.pop_back();
    for (const auto& j : s.joints) {
      if (j.parent == link && reached.insert(j.child).second) todo.push_back(j.child);
    }
  }
  for (const auto& j : s.joints) {
    if (!reached.count(j.child)) {
      throw core::InputError(located(file, j.line) + "kinematic loop: joint '" + j.name +
                             "' lies on a cycle of links not connected to the root '" +
                             roots.front() + "'");
    }
  }
  s.root = roots.front();
  return s;
}

}  // namespace periskin::robot
