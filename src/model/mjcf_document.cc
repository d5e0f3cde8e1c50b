#include "model/mjcf_document.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/mjcf_xml.h"

namespace mmc::model {
namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;
using mjcf::Attr;
using mjcf::Describe;
using mjcf::ForEach;
using mjcf::kSourceAttr;
using mjcf::NoteOnce;
using mjcf::RewriteMuJoCo3;

namespace {

constexpr int kMaxIncludeDepth = 16;

bool ReadFile(const fs::path& p, std::string* bytes) {
  std::ifstream f(p, std::ios::binary);
  if (!f) return false;
  std::stringstream s;
  s << f.rdbuf();
  *bytes = s.str();
  return static_cast<bool>(f) || f.eof();
}

struct Loader {
  Problems* problems;
  fs::path top_dir;

  // Parses `path` into `doc`, every element tagged with its source; false on failure.
  bool Parse(const fs::path& path, XMLDocument* doc, const std::string& named_by) {
    std::string text;
    if (!ReadFile(path, &text)) {
      problems->Add(named_by + "cannot read '" + path.string() + "'");
      return false;
    }
    if (doc->Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
      problems->Add(path.string() + ":" + std::to_string(doc->ErrorLineNum()) +
                    ": not well-formed XML: " + doc->ErrorStr());
      return false;
    }
    const std::string file = path.string();
    ForEach(doc->RootElement(), [&](XMLElement* e) {
      e->SetAttribute(kSourceAttr, (file + ":" + std::to_string(e->GetLineNum())).c_str());
    });
    return true;
  }

  // Replaces every <include> below `root` (of a file in `dir`) by the included file's
  // children, recursively.
  void Inline(XMLDocument* doc, XMLElement* root, const fs::path& dir, int depth) {
    std::vector<XMLElement*> includes;
    ForEach(root, [&](XMLElement* e) {
      if (std::strcmp(e->Name(), "include") == 0) includes.push_back(e);
    });
    for (XMLElement* inc : includes) {
      const std::string file = Attr(inc, "file");
      if (file.empty()) {
        problems->Add(Describe(inc) + ": names no file");
      } else if (depth >= kMaxIncludeDepth) {
        problems->Add(Describe(inc) + ": includes nest deeper than " + std::to_string(kMaxIncludeDepth));
      } else {
        const fs::path path = fs::path(file).is_absolute() ? fs::path(file) : dir / file;
        XMLDocument sub;
        if (Parse(path, &sub, Describe(inc) + ": ")) {
          XMLElement* sub_root = sub.RootElement();
          if (std::strcmp(sub_root->Name(), "mujoco") != 0) {
            problems->Add(Describe(sub_root) + ": an included file's top element must be <mujoco>");
          } else {
            Inline(&sub, sub_root, path.parent_path(), depth + 1);
            tinyxml2::XMLNode* after = inc->PreviousSibling();
            for (XMLElement* c = sub_root->FirstChildElement(); c; c = c->NextSiblingElement()) {
              tinyxml2::XMLNode* clone = c->DeepClone(doc);
              after = after ? inc->Parent()->InsertAfterChild(after, clone) : inc->Parent()->InsertFirstChild(clone);
            }
          }
        }
      }
      inc->Parent()->DeleteChild(inc);
    }
  }
};

// The compiler's folder for an asset kind, "" if none is set.
std::string AssetDir(XMLElement* root, const std::string& kind) {
  std::string dir, asset_dir;
  ForEach(root, [&](XMLElement* e) {
    if (std::strcmp(e->Name(), "compiler") != 0) return;
    if (e->Attribute(kind.c_str())) dir = Attr(e, kind.c_str());
    if (e->Attribute("assetdir")) asset_dir = Attr(e, "assetdir");
  });
  return dir.empty() ? asset_dir : dir;
}

// Reads every asset file an element below `root` names (mesh_dir and texture_dir: the
// compiler's folders) into `assets`, under a flat name the element then gives.
void StageAssets(XMLElement* root, const fs::path& top_dir, std::map<std::string, std::string>* assets,
                 Problems* problems) {
  // asset files: from the naming file's folder, then the top file's, each joined with
  // the compiler's folder for its kind; staged under a flat name
  const std::string mesh_dir = AssetDir(root, "meshdir"), texture_dir = AssetDir(root, "texturedir");
  int staged = 0;
  ForEach(root, [&](XMLElement* e) {
    const std::string tag = e->Name();
    const bool mesh_like = tag == "mesh" || tag == "skin" || tag == "hfield";
    if (!mesh_like && tag != "texture") return;
    const std::string& kind_dir = tag == "texture" ? texture_dir : mesh_dir;
    for (const char* attr : {"file", "fileback", "filedown", "filefront", "fileleft", "fileright", "fileup"}) {
      const std::string file = Attr(e, attr);
      if (file.empty()) continue;
      const std::string source = Attr(e, kSourceAttr);
      const fs::path named_in = fs::path(source.substr(0, source.rfind(':'))).parent_path();
      std::vector<fs::path> tried;
      if (fs::path(file).is_absolute()) {
        tried = {fs::path(file)};
      } else {
        tried = {named_in / kind_dir / file};
        if (named_in != top_dir) tried.push_back(top_dir / kind_dir / file);
      }
      std::string bytes;
      bool found = false;
      for (const fs::path& p : tried) {
        if (ReadFile(p, &bytes)) {
          found = true;
          break;
        }
      }
      if (!found) {
        std::string looked;
        for (const fs::path& p : tried) looked += (looked.empty() ? "" : ", ") + p.lexically_normal().string();
        problems->Add(Describe(e) + ": cannot read " + attr + " '" + file + "' (looked at " + looked + ")");
        continue;
      }
      // MuJoCo names an unnamed asset after its file: it keeps that name under the new one
      if (std::strcmp(attr, "file") == 0 && !e->Attribute("name")) {
        e->SetAttribute("name", fs::path(file).stem().string().c_str());
      }
      const std::string flat = "mmc_asset" + std::to_string(staged++) + "_" + fs::path(file).filename().string();
      (*assets)[flat] = std::move(bytes);
      e->SetAttribute(attr, flat.c_str());
    }
  });
  ForEach(root, [&](XMLElement* e) {
    if (std::strcmp(e->Name(), "compiler") != 0) return;
    for (const char* a : {"meshdir", "texturedir", "assetdir"}) e->DeleteAttribute(a);
  });

}

}  // namespace

void Problems::ThrowIfAny(const std::string& source) const {
  if (list_.empty()) return;
  std::string msg = source + ": " + std::to_string(list_.size()) +
                    (list_.size() == 1 ? " problem" : " problems") + " loading the robot";
  for (const std::string& p : list_) msg += "\n  " + p;
  throw ConfigError(msg);
}

std::unique_ptr<MjcfDocument> MjcfDocument::Load(const std::string& path, Problems* problems) {
  std::unique_ptr<MjcfDocument> d(new MjcfDocument());
  d->path_ = path;
  Loader l{problems, fs::path(path).parent_path()};
  if (!l.Parse(path, &d->doc_, "")) return d;
  XMLElement* root = d->doc_.RootElement();
  if (std::strcmp(root->Name(), "mujoco") != 0) {
    problems->Add(Describe(root) + ": the top element of an MJCF file must be <mujoco>");
    return d;
  }
  l.Inline(&d->doc_, root, l.top_dir, 0);

  StageAssets(root, l.top_dir, &d->assets_, problems);
  RewriteMuJoCo3(&d->doc_, root, path, &d->joint_force_ranges_, problems);
  return d;
}

XMLElement* MjcfDocument::Find(const std::string& tag, const std::string& name) const {
  XMLElement* found = nullptr;
  ForEach(const_cast<XMLElement*>(doc_.RootElement()), [&](XMLElement* e) {
    if (found || Attr(e, "name") != name) return;
    // "actuator": any element of the actuator section
    const bool is_actuator = std::strcmp(e->Parent()->ToElement() ? e->Parent()->ToElement()->Name() : "", "actuator") == 0;
    if (tag == "actuator" ? is_actuator : tag == e->Name()) found = e;
  });
  return found;
}

void MjcfDocument::NoteOnce(const std::string& where, const std::string& what) const {
  model::NoteOnce(path_, where, what);
}

std::string MjcfDocument::Where(const std::string& tag, const std::string& name) const {
  const XMLElement* e = doc_.RootElement() ? Find(tag, name) : nullptr;
  return e ? Describe(e) : path_;
}

namespace {

void AddSite(XMLElement* body, const std::string& name, const double pos[3], double size) {
  XMLElement* s = body->InsertNewChildElement("site");
  s->SetAttribute("name", name.c_str());
  std::ostringstream p;
  p.precision(17);
  p << pos[0] << " " << pos[1] << " " << pos[2];
  s->SetAttribute("pos", p.str().c_str());
  s->SetAttribute("type", "sphere");
  s->SetAttribute("size", size);
  s->SetAttribute("group", 4);
}

}  // namespace

bool MjcfDocument::AddSiteToBody(const std::string& body, const std::string& name, const double pos[3],
                                 double size) {
  XMLElement* b = Find("body", body);
  if (b) AddSite(b, name, pos, size);
  return b != nullptr;
}

bool MjcfDocument::AddSiteBesideGeom(const std::string& geom, const std::string& name, const double pos[3],
                                     double size) {
  XMLElement* g = Find("geom", geom);
  if (g) AddSite(g->Parent()->ToElement(), name, pos, size);
  return g != nullptr;
}

void MjcfDocument::AddSensor(const std::string& type, const std::string& name, const std::string& site) {
  XMLElement* root = doc_.RootElement();
  XMLElement* sensors = root->LastChildElement("sensor");
  if (!sensors) sensors = root->InsertNewChildElement("sensor");
  XMLElement* s = sensors->InsertNewChildElement(type.c_str());
  s->SetAttribute("name", name.c_str());
  if (type == "framequat") {
    s->SetAttribute("objtype", "site");
    s->SetAttribute("objname", site.c_str());
  } else {
    s->SetAttribute("site", site.c_str());
  }
}

ModelPtr MjcfDocument::Compile(const TerrainParams& terrain) const {
  XMLDocument copy;
  doc_.DeepCopy(&copy);
  ForEach(copy.RootElement(), [](XMLElement* e) { e->DeleteAttribute(kSourceAttr); });
  tinyxml2::XMLPrinter printer;
  copy.Print(&printer);
  const std::string robot_name = fs::path(path_).filename().string();
  const std::string scene = BuildSceneXml(terrain, robot_name);

  // the VFS is large (it holds fixed arrays): keep it off the stack
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  auto add = [&](const std::string& name, const char* data, std::size_t size) {
    if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(size)) != 0) {
      mj_deleteVFS(vfs.get());
      throw ConfigError(path_ + ": cannot stage '" + name + "' for MuJoCo");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], data, size);
  };
  add(robot_name, printer.CStr(), printer.CStrSize() - 1);
  add("scene.xml", scene.data(), scene.size());
  for (const auto& [name, bytes] : assets_) add(name, bytes.data(), bytes.size());
  char error[1024] = "";
  ModelPtr m(mj_loadXML("scene.xml", vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (!m) throw ConfigError(path_ + ": MuJoCo could not compile the model: " + error);
  return m;
}

ModelPtr LoadScene(const std::string& robot_xml_path, const TerrainParams& terrain) {
  CheckParams(terrain, "terrain");
  Problems problems;
  std::unique_ptr<MjcfDocument> doc = MjcfDocument::Load(robot_xml_path, &problems);
  problems.ThrowIfAny(robot_xml_path);
  return doc->Compile(terrain);
}

}  // namespace mmc::model
