// The MuJoCo 3 syntax a published MJCF may use, rewritten into MuJoCo 2.2.2's.
#include <cstring>
#include <string>
#include <vector>

#include "model/mjcf_xml.h"

namespace mmc::model::mjcf {
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

namespace {

// MuJoCo's default classes, to resolve an attribute as its compiler does: from the element
// itself, else from its class (its own, else the nearest enclosing body's childclass, else
// "main") and that class's ancestors.
class DefaultClasses {
 public:
  explicit DefaultClasses(XMLElement* root) {
    ForEach(root, [&](XMLElement* e) {
      if (std::strcmp(e->Name(), "default") != 0) return;
      const XMLElement* parent = e->Parent()->ToElement();
      const bool top = !parent || std::strcmp(parent->Name(), "default") != 0;
      if (e->Attribute("class")) {
        by_class_[Attr(e, "class")] = e;
      } else if (top) {
        by_class_["main"] = e;
      }
    });
  }

  // `attr` of `e` as the compiler resolves it; null if neither e nor its classes set it.
  const char* Resolve(const XMLElement* e, const char* attr) const {
    if (e->Attribute(attr)) return e->Attribute(attr);
    std::string cls = Attr(e, "class");
    for (const XMLNode* n = e->Parent(); cls.empty() && n && n->ToElement(); n = n->Parent()) {
      if (std::strcmp(n->ToElement()->Name(), "body") == 0) cls = Attr(n->ToElement(), "childclass");
    }
    const auto found = by_class_.find(cls.empty() ? "main" : cls);
    for (const XMLElement* d = found == by_class_.end() ? nullptr : found->second;
         d && std::strcmp(d->Name(), "default") == 0; d = d->Parent()->ToElement()) {
      const XMLElement* c = d->FirstChildElement(e->Name());
      if (c && c->Attribute(attr)) return c->Attribute(attr);
    }
    return nullptr;
  }

 private:
  std::map<std::string, const XMLElement*> by_class_;
};

// MuJoCo 3 attributes that 2.2.2 rejects and that change nothing the controller or the
// plant computes: dropped.
struct Dropped {
  const char* tag;
  const char* attr;
  const char* what;
};
constexpr Dropped kDropped[] = {
    {"global", "ellipsoidinertia", "dropped <visual><global ellipsoidinertia> (MuJoCo 3; drawing only)"},
    {"camera", "resolution", "dropped a camera's resolution (MuJoCo 3's camera sensor; rendering here sets its own size)"},
    {"material", "metallic", "dropped a material's metallic (MuJoCo 3's physically based rendering)"},
    {"material", "roughness", "dropped a material's roughness (MuJoCo 3's physically based rendering)"},
    // a servo runs as a torque motor or is refused (MakeTorqueSources), so its MuJoCo 3 gains go
    {"position", "kv", "dropped a position servo's kv (MuJoCo 3): servos run as torque motors or are refused"},
    {"position", "dampratio", "dropped a position servo's dampratio (MuJoCo 3): servos run as torque motors or are refused"},
    {"position", "inheritrange", "dropped a position servo's inheritrange (MuJoCo 3): servos run as torque motors or are refused"},
};

}  // namespace

void RewriteMuJoCo3(XMLDocument* doc, XMLElement* root, const std::string& path,
                    std::map<std::string, std::array<double, 2>>* joint_force_ranges, Problems* problems) {
  auto note = [&](const XMLElement* e, const std::string& what) { NoteOnce(path, Attr(e, kSourceAttr), what); };
  const DefaultClasses classes(root);
  const XMLElement* range_without_limited = nullptr;
  std::vector<XMLElement*> compilers, with_force_range;
  ForEach(root, [&](XMLElement* e) {
    const std::string tag = e->Name();
    if (tag == "compiler") compilers.push_back(e);
    for (const auto& [range, limited] : {std::pair{"range", "limited"}, {"ctrlrange", "ctrllimited"},
                                          {"forcerange", "forcelimited"}}) {
      if (e->Attribute(range) && !e->Attribute(limited) && tag != "default" && !range_without_limited) {
        range_without_limited = e;
      }
    }
    if (tag == "option" && Attr(e, "integrator") == "implicitfast") {
      e->SetAttribute("integrator", "implicit");
      note(e, "integrator 'implicitfast' (MuJoCo 3) runs as 'implicit'");
    }
    for (const Dropped& d : kDropped) {
      if (tag == d.tag && e->Attribute(d.attr)) {
        e->DeleteAttribute(d.attr);
        note(e, d.what);
      }
    }
    if (tag == "joint" && !Attr(e, "name").empty()) {
      const char* range = classes.Resolve(e, "actuatorfrcrange");
      const char* limited = classes.Resolve(e, "actuatorfrclimited");
      std::array<double, 2> r{};
      if (range && !(limited && std::string(limited) == "false")) {
        if (std::sscanf(range, "%lf %lf", &r[0], &r[1]) != 2 || !(r[0] <= 0.0 && r[1] >= 0.0)) {
          problems->Add(Describe(e) + ": actuatorfrcrange '" + range + "' must be two numbers, lower <= 0 <= upper, N m");
        } else {
          (*joint_force_ranges)[Attr(e, "name")] = r;
          note(e, "a joint's actuatorfrcrange (MuJoCo 3) limits its actuator's torque");
        }
      }
    }
    if (tag == "joint" && (e->Attribute("actuatorfrcrange") || e->Attribute("actuatorfrclimited"))) {
      with_force_range.push_back(e);
    }
  });
  for (XMLElement* e : with_force_range) {
    e->DeleteAttribute("actuatorfrcrange");
    e->DeleteAttribute("actuatorfrclimited");
  }
  if (range_without_limited) {
    bool set = false;
    for (XMLElement* c : compilers) set = set || c->Attribute("autolimits");
    if (!set) {
      XMLElement* c = compilers.empty() ? root->InsertFirstChild(doc->NewElement("compiler"))->ToElement()
                                        : compilers.front();
      c->SetAttribute("autolimits", "true");
      note(range_without_limited, "a range without its 'limited' flag: compiler autolimits=\"true\", as in MuJoCo 3");
    }
  }
}


}  // namespace mmc::model::mjcf
