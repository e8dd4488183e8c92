#include "sim_plant/mujoco/floating_model.h"

#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace strider::plant {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the MJCF MuJoCo saved");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A temporary file removed when it goes out of scope (MuJoCo 2.2.2 only
// loads XML from files; mjVFS would need the same round trip).
struct TempFile {
  std::string path;
  explicit TempFile(const char* suffix) {
    std::array<char, 64> tmpl{};
    std::snprintf(tmpl.data(), tmpl.size(), "/tmp/strider_mjcf_XXXXXX%s", suffix);
    const int fd = mkstemps(tmpl.data(), static_cast<int>(std::char_traits<char>::length(suffix)));
    if (fd < 0) throw std::runtime_error("load_floating_model: cannot create a temporary file in /tmp");
    close(fd);
    path = tmpl.data();
  }
  ~TempFile() { std::remove(path.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
};

void insert_after(std::string& xml, const std::string& anchor, const std::string& text, const std::string& what) {
  const auto pos = xml.find(anchor);
  if (pos == std::string::npos) throw std::runtime_error("load_floating_model: no " + what + " in saved MJCF");
  xml.insert(pos + anchor.size(), text);
}

// MuJoCo's error text spans lines ("XML parse error 8:\nError document empty."): one line, for logs.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (std::size_t p; (p = text.find('\n')) != std::string::npos;) text.replace(p, 1, " ");
  return text;
}

}  // namespace

MjModelPtr load_floating_model(const std::string& urdf_path, const FloatingModelOptions& options) {
  std::array<char, 1024> err{};
  MjModelPtr fixed(mj_loadXML(urdf_path.c_str(), nullptr, err.data(), static_cast<int>(err.size())));
  if (!fixed) throw std::runtime_error(urdf_path + ": MuJoCo could not load the URDF (expected a URDF XML file): " +
                                       one_line(err.data()));
  if (fixed->nbody < 2) throw std::runtime_error(urdf_path + ": URDF has no root link below the world");

  TempFile saved(".xml");
  if (!mj_saveLastXML(saved.path.c_str(), fixed.get(), err.data(), static_cast<int>(err.size())))
    throw std::runtime_error(urdf_path + ": MuJoCo could not save the compiled model: " + err.data());
  std::string xml = read_file(saved.path);

  // The root link is the first body under <worldbody>: give it a free joint.
  const std::string root = mj_id2name(fixed.get(), mjOBJ_BODY, 1);
  const std::string root_open = "<body name=\"" + root + "\"";
  auto body_pos = xml.find(root_open);
  if (body_pos == std::string::npos) throw std::runtime_error(urdf_path + ": root body missing in saved MJCF");
  const auto tag_end = xml.find('>', body_pos);
  xml.insert(tag_end + 1, "\n      <freejoint name=\"" + options.free_joint_name + "\"/>");

  if (!options.world_xml.empty()) insert_after(xml, "<worldbody>", "\n" + options.world_xml, "<worldbody>");
  if (!options.option_xml.empty()) insert_after(xml, "<mujoco model=\"" + std::string(fixed->names) + "\">",
                                                "\n" + options.option_xml, "<mujoco> root");
  if (!options.default_xml.empty()) {
    const auto d = xml.find("<default/>");
    if (d != std::string::npos) {
      xml.replace(d, 10, "<default>\n" + options.default_xml + "\n</default>");
    } else {
      insert_after(xml, "<default>", "\n" + options.default_xml, "<default>");
    }
  }

  TempFile edited(".xml");
  {
    std::ofstream out(edited.path);
    out << xml;
  }
  MjModelPtr floating(mj_loadXML(edited.path.c_str(), nullptr, err.data(), static_cast<int>(err.size())));
  if (!floating) throw std::runtime_error(urdf_path + ": MuJoCo rejected the floating-base model: " + one_line(err.data()));
  return floating;
}

}  // namespace strider::plant
