#include "robot_files/robot_file.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/mjcf_text.h"
#include "robot_files/urdf_to_mjcf.h"
#include "scenario/object_mesh.h"

namespace graspsim::robot_files {

using scenario::InlineMesh;
using scenario::MeshAxes;
using scenario::MeshError;
using scenario::RobotFrame;
using scenario::RobotSpec;
using scenario::TriangleMesh;
using scenario::inlineMesh;
using scenario::mujocoReadsMesh;
using scenario::readMeshCached;
namespace {

using common::mjcf::num;

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr std::uintmax_t kMaxModelBytes = 64u << 20;  // an MJCF is text; meshes are apart
constexpr int kMaxIncludeDepth = 16;
// The frames graspsim adds for robot.names.{tcp,flange} given as a body and an offset.
constexpr const char* kTcpSite = "graspsim_tcp";
constexpr const char* kFlangeSite = "graspsim_flange";

std::string at(const std::string& file, int line) { return file + ":" + std::to_string(line); }

// Keywords of MuJoCo releases after 2.2 that users' models carry, and what 2.2 has instead.
struct NewerKeyword {
  const char* element;    // the element, or "*" for any
  const char* attribute;  // nullptr: the element itself is new
  const char* value;      // nullptr: any value of the attribute
  const char* instead;
};

constexpr NewerKeyword kNewerKeywords[] = {
    {"option", "integrator", "implicitfast", "integrator=\"implicit\" (or \"Euler\", \"RK4\")"},
    {"position", "kv", nullptr, "a <velocity> actuator on the same joint, or joint damping"},
    {"position", "dampratio", nullptr, "joint damping"},
    {"position", "inheritrange", nullptr, "an explicit ctrlrange"},
    {"general", "dampratio", nullptr, "joint damping"},
    {"*", "actearly", nullptr, "nothing: remove it"},
    {"joint", "actuatorfrcrange", nullptr, "the actuator's forcerange"},
    {"option", "actuatorgroupdisable", nullptr, "nothing: remove it"},
    {"option", "ccd_iterations", nullptr, "nothing: remove it"},
    {"option", "ccd_tolerance", nullptr, "nothing: remove it"},
    {"option", "ls_iterations", nullptr, "nothing: remove it"},
    {"option", "ls_tolerance", nullptr, "nothing: remove it"},
    {"flag", "nativeccd", nullptr, "nothing: remove it"},
    {"flag", "eulerdamp", nullptr, "nothing: remove it"},
    {"compiler", "assetdir", nullptr, "meshdir and texturedir"},
    {"geom", "type", "sdf", "a mesh or primitive geom"},
    {"frame", nullptr, nullptr, "the frame's pos and quat on each child body, geom and site"},
    {"replicate", nullptr, nullptr, "the copies written out"},
    {"flexcomp", nullptr, nullptr, "nothing in MuJoCo 2.2"},
    {"flex", nullptr, nullptr, "nothing in MuJoCo 2.2"},
    {"attach", nullptr, nullptr, "the attached model's bodies written in place"},
    {"extension", nullptr, nullptr, "nothing: MuJoCo 2.2 has no plugins"},
    {"plugin", nullptr, nullptr, "nothing: MuJoCo 2.2 has no plugins"},
};

void checkKeywords(const XMLElement* e, const std::string& file, std::vector<std::string>& errors) {
  for (; e != nullptr; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    for (const NewerKeyword& k : kNewerKeywords) {
      if (k.element != name && std::string(k.element) != "*") continue;
      std::string what;
      if (k.attribute == nullptr) {
        what = "<" + name + "> is not an element of MuJoCo 2.2";
      } else if (const char* v = e->Attribute(k.attribute)) {
        if (k.value != nullptr && std::string(v) != k.value) continue;
        what = k.value != nullptr ? std::string(k.attribute) + "=\"" + v + "\" of <" + name + ">"
                                  : "attribute '" + std::string(k.attribute) + "' of <" + name + ">";
        what += " is newer than MuJoCo 2.2";
      } else {
        continue;
      }
      errors.push_back(at(file, e->GetLineNum()) + ": error: " + what + "; use " + k.instead);
    }
    checkKeywords(e->FirstChildElement(), file, errors);
  }
}

// Reads a regular file of at most kMaxModelBytes into doc; false with the error added if not.
bool loadXml(const fs::path& path, XMLDocument& doc, std::vector<std::string>& errors) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    errors.push_back(path.string() + ": error: not a regular file");
    return false;
  }
  if (fs::file_size(path, ec) > kMaxModelBytes) {
    errors.push_back(path.string() + ": error: larger than " + std::to_string(kMaxModelBytes >> 20) +
                     " MiB; not a robot model");
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    errors.push_back(path.string() + ": error: cannot read the file");
    return false;
  }
  const std::string s = text.str();
  if (doc.Parse(s.data(), s.size()) != tinyxml2::XML_SUCCESS) {
    // tinyxml2's ErrorStr is "Error=NAME ErrorID=N (0xN) Line number=L[: detail]".
    const std::string detail = doc.ErrorStr();
    const size_t colon = detail.find(": ", detail.find("Line number="));
    std::string why = doc.ErrorName();
    if (colon != std::string::npos) why += " (" + detail.substr(colon + 2) + ")";
    errors.push_back(at(path.string(), std::max(doc.ErrorLineNum(), 1)) +
                     ": error: the robot model is not well-formed XML: " + why);
    return false;
  }
  const XMLElement* root = doc.RootElement();
  if (root == nullptr || std::string(root->Name()) != "mujoco") {
    const std::string got = root == nullptr ? "nothing" : "<" + std::string(root->Name()) + ">";
    errors.push_back(at(path.string(), root == nullptr ? 1 : root->GetLineNum()) +
                     ": error: a robot model's root element is <mujoco> (MJCF) or <robot> (URDF), got " + got);
    return false;
  }
  return true;
}

// Whether the file is a URDF (its root element is <robot>); anything unreadable is left to
// loadXml's errors.
bool isUrdf(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || fs::file_size(path, ec) > kMaxModelBytes) return false;
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  XMLDocument doc;
  const std::string s = text.str();
  return doc.Parse(s.data(), s.size()) == tinyxml2::XML_SUCCESS && doc.RootElement() != nullptr &&
         std::string(doc.RootElement()->Name()) == "robot";
}

struct Context {
  fs::path model_dir;  // the main model file's folder: includes and assets are relative to it
  std::vector<std::string> errors, notes;
  std::set<std::string> open;  // the include chain, against cycles
  std::vector<std::string> files;  // every file read or named, in order (RobotFile::files)
};

// Replaces every <include> below `parent` in doc by the children of the included file's root,
// after checking that file's keywords.
void inlineIncludes(XMLDocument& doc, XMLElement* parent, const std::string& file, Context& cx, int depth) {
  for (XMLElement* e = parent->FirstChildElement(); e != nullptr;) {
    XMLElement* next = e->NextSiblingElement();
    if (std::string(e->Name()) != "include") {
      inlineIncludes(doc, e, file, cx, depth);
      e = next;
      continue;
    }
    const char* name = e->Attribute("file");
    const std::string where = at(file, e->GetLineNum());
    if (name == nullptr) {
      cx.errors.push_back(where + ": error: <include> without a file");
    } else if (depth >= kMaxIncludeDepth) {
      cx.errors.push_back(where + ": error: includes nested deeper than " + std::to_string(kMaxIncludeDepth));
    } else {
      fs::path path = fs::path(name).is_absolute() ? fs::path(name) : cx.model_dir / name;
      path = path.lexically_normal();
      XMLDocument included;
      if (cx.open.count(path.string())) {
        cx.errors.push_back(where + ": error: '" + path.string() + "' includes itself");
      } else if (loadXml(path, included, cx.errors)) {
        cx.files.push_back(path.string());
        checkKeywords(included.RootElement(), path.string(), cx.errors);
        cx.open.insert(path.string());
        inlineIncludes(included, included.RootElement(), path.string(), cx, depth + 1);
        cx.open.erase(path.string());
        tinyxml2::XMLNode* after = e;
        for (const XMLElement* c = included.RootElement()->FirstChildElement(); c != nullptr;
             c = c->NextSiblingElement()) {
          after = parent->InsertAfterChild(after, c->DeepClone(&doc));
        }
      }
    }
    parent->DeleteChild(e);
    e = next;
  }
}

// A mesh MuJoCo 2.2 cannot read (.dae, .glb, .ply, ...: it reads STL, OBJ and MSH) read through
// assimp as written (a link's mesh is in its frame) and given inline; its scale stays.
void inlineForeignMesh(XMLElement* mesh, const std::string& file, const std::string& model_file, Context& cx) {
  try {
    const std::shared_ptr<const TriangleMesh> data = readMeshCached(file, MeshAxes::kAsWritten);
    const InlineMesh text = inlineMesh(*data);
    mesh->DeleteAttribute("file");
    mesh->SetAttribute("vertex", text.vertex.c_str());
    mesh->SetAttribute("face", text.face.c_str());
  } catch (const MeshError& e) {
    cx.errors.push_back(at(model_file, mesh->GetLineNum()) + ": error: " + e.what());
  }
}

// The compiler's meshdir and texturedir (removed from the document: the paths become absolute);
// meshes MuJoCo cannot read given inline.
void absoluteAssetPaths(XMLElement* root, const std::string& model_file, Context& cx) {
  std::string meshdir, texturedir;
  for (XMLElement* c = root->FirstChildElement("compiler"); c != nullptr; c = c->NextSiblingElement("compiler")) {
    if (const char* v = c->Attribute("meshdir")) meshdir = v;
    if (const char* v = c->Attribute("texturedir")) texturedir = v;
    c->DeleteAttribute("meshdir");
    c->DeleteAttribute("texturedir");
  }
  const auto absolute = [&cx](const std::string& dir, const char* file) {
    if (fs::path(file).is_absolute()) return fs::path(file).string();
    return (cx.model_dir / dir / file).lexically_normal().string();
  };
  static constexpr const char* kCubeFaces[] = {"file", "fileright", "fileleft", "fileup",
                                               "filedown", "filefront", "fileback"};
  for (XMLElement* asset = root->FirstChildElement("asset"); asset != nullptr;
       asset = asset->NextSiblingElement("asset")) {
    for (XMLElement* a = asset->FirstChildElement(); a != nullptr; a = a->NextSiblingElement()) {
      const std::string kind = a->Name();
      if (kind == "texture") {
        for (const char* attribute : kCubeFaces) {
          if (const char* f = a->Attribute(attribute)) {
            a->SetAttribute(attribute, absolute(texturedir, f).c_str());
            cx.files.push_back(a->Attribute(attribute));
          }
        }
      } else if (const char* f = a->Attribute("file")) {
        const std::string file = absolute(kind == "mesh" || kind == "skin" ? meshdir : "", f);
        a->SetAttribute("file", file.c_str());
        cx.files.push_back(file);
        if (kind == "mesh" && !mujocoReadsMesh(file)) inlineForeignMesh(a, file, model_file, cx);
      }
    }
  }
}

void dropKeyframes(XMLElement* root, const std::string& file, Context& cx) {
  while (XMLElement* k = root->FirstChildElement("keyframe")) {
    int keys = 0;
    for (const XMLElement* key = k->FirstChildElement("key"); key != nullptr; key = key->NextSiblingElement("key")) ++keys;
    cx.notes.push_back(at(file, k->GetLineNum()) + ": note: the model's <keyframe> (" + std::to_string(keys) +
                       " keys) is not used: the scene adds objects with free joints, which change qpos's "
                       "size, and the scenario's robot.home is the start pose");
    root->DeleteChild(k);
  }
}

XMLElement* findBody(XMLElement* e, const std::string& name) {
  for (; e != nullptr; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == "body" && e->Attribute("name", name.c_str())) return e;
    if (XMLElement* found = findBody(e->FirstChildElement(), name)) return found;
  }
  return nullptr;
}

// The site a frame names, adding graspsim's site in its body when it is a body and an offset;
// a body that does not exist is left to the scene's check of every name.
std::string frameSite(XMLDocument& doc, const RobotFrame& frame, const char* site_name) {
  if (!frame.site.empty()) return frame.site;
  if (XMLElement* body = findBody(doc.RootElement()->FirstChildElement("worldbody"), frame.body)) {
    XMLElement* site = doc.NewElement("site");
    site->SetAttribute("name", site_name);
    site->SetAttribute("pos", (num(frame.offset.x()) + " " + num(frame.offset.y()) + " " + num(frame.offset.z())).c_str());
    site->SetAttribute("size", "0.004");
    site->SetAttribute("group", "5");
    body->InsertFirstChild(site);
  }
  return site_name;
}

void collectGeomNames(const XMLElement* e, std::set<std::string>& names) {
  for (; e != nullptr; e = e->NextSiblingElement()) {
    if (const char* name = e->Attribute("name"); name != nullptr && std::string(e->Name()) == "geom") names.insert(name);
    collectGeomNames(e->FirstChildElement(), names);
  }
}

}  // namespace

RobotFile prepareRobotFile(const RobotSpec& robot) {
  const fs::path path = fs::path(robot.model).lexically_normal();
  Context cx;
  cx.model_dir = path.parent_path();
  cx.open.insert(path.string());
  cx.files.push_back(path.string());
  XMLDocument doc;
  if (isUrdf(path)) {
    const std::string mjcf = urdfToMjcf(robot, cx.notes);  // throws its errors itself
    if (doc.Parse(mjcf.data(), mjcf.size()) != tinyxml2::XML_SUCCESS) {
      throw RobotFileError(path.string() + ": error: internal: the URDF's MJCF does not parse: " + doc.ErrorStr());
    }
  } else if (loadXml(path, doc, cx.errors)) {
    checkKeywords(doc.RootElement(), path.string(), cx.errors);
    inlineIncludes(doc, doc.RootElement(), path.string(), cx, 0);
  }
  if (!cx.errors.empty()) {
    std::string message;
    for (const std::string& e : cx.errors) message += (message.empty() ? "" : "\n") + e;
    throw RobotFileError(message);
  }
  XMLElement* root = doc.RootElement();
  absoluteAssetPaths(root, path.string(), cx);
  if (!cx.errors.empty()) {
    std::string message;
    for (const std::string& e : cx.errors) message += (message.empty() ? "" : "\n") + e;
    throw RobotFileError(message);
  }
  dropKeyframes(root, path.string(), cx);
  RobotFile out;
  out.tcp_site = frameSite(doc, robot.names.tcp, kTcpSite);
  out.flange_site = frameSite(doc, robot.names.flange, kFlangeSite);
  collectGeomNames(root, out.geom_names);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml.assign(printer.CStr(), static_cast<size_t>(printer.CStrSize() > 0 ? printer.CStrSize() - 1 : 0));
  out.notes = std::move(cx.notes);
  out.files = std::move(cx.files);
  return out;
}

namespace {

mjModel* compileFromMemory(const RobotFile& robot, const std::string* scene_xml, std::string& error) {
  static constexpr const char* kSceneFileName = "graspsim_scene.xml";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const auto add = [&vfs](const char* name, const std::string& text) {
    if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(text.size())) != 0) {
      mj_deleteVFS(&vfs);
      throw RobotFileError("cannot create the MuJoCo virtual file " + std::string(name));
    }
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], text.data(), text.size());
  };
  add(kRobotFileName, robot.xml);
  if (scene_xml != nullptr) add(kSceneFileName, *scene_xml);
  char buffer[1024] = "";
  mjModel* m = mj_loadXML(scene_xml != nullptr ? kSceneFileName : kRobotFileName, &vfs, buffer, sizeof buffer);
  mj_deleteVFS(&vfs);
  error = buffer;
  return m;
}

}  // namespace

mjModel* compileRobotAlone(const RobotFile& robot, std::string& error) {
  return compileFromMemory(robot, nullptr, error);
}

mjModel* compileScene(const RobotFile& robot, const std::string& scene_xml, std::string& error) {
  return compileFromMemory(robot, &scene_xml, error);
}

}  // namespace graspsim::robot_files
