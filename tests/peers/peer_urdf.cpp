#include "peer_urdf.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace rodyn {
namespace peers {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string write_temp(const std::string& text, const std::string& stem, const std::string& ext) {
  static int counter = 0;
  const char* dir = std::getenv("TMPDIR");
  const std::string path = std::string(dir ? dir : "/tmp") + "/rodyn_peer_" + stem + "_" +
                           std::to_string(::getpid()) + "_" + std::to_string(counter++) + ext;
  std::ofstream out(path);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
  return path;
}

namespace {

// Removes every element <tag ...>...</tag> or <tag .../> (no nesting of the same tag).
std::string remove_elements(std::string xml, const std::string& tag) {
  const std::string open = "<" + tag;
  const std::string close = "</" + tag + ">";
  std::size_t pos = 0;
  while ((pos = xml.find(open, pos)) != std::string::npos) {
    const char next = xml[pos + open.size()];
    if (next != ' ' && next != '>' && next != '/' && next != '\n' && next != '\t') {
      pos += open.size();
      continue;
    }
    const std::size_t gt = xml.find('>', pos);
    if (gt == std::string::npos) break;
    std::size_t end;
    if (xml[gt - 1] == '/') {
      end = gt + 1;
    } else {
      end = xml.find(close, gt);
      if (end == std::string::npos) break;
      end += close.size();
    }
    xml.erase(pos, end - pos);
  }
  return xml;
}

// Extent [begin, end) of the element <tag ...> whose opening tag contains `attr`.
bool find_element(const std::string& xml, const std::string& tag, const std::string& needle,
                  std::size_t& begin, std::size_t& end) {
  const std::string open = "<" + tag + " ";
  const std::string close = "</" + tag + ">";
  std::size_t pos = 0;
  while ((pos = xml.find(open, pos)) != std::string::npos) {
    const std::size_t gt = xml.find('>', pos);
    std::size_t e;
    if (xml[gt - 1] == '/') {
      e = gt + 1;
    } else {
      e = xml.find(close, gt) + close.size();
    }
    if (xml.substr(pos, e - pos).find(needle) != std::string::npos) {
      begin = pos;
      end = e;
      return true;
    }
    pos = e;
  }
  return false;
}

}  // namespace

std::string strip_visual_collision(std::string xml) {
  return remove_elements(remove_elements(std::move(xml), "visual"), "collision");
}

std::string remove_links(std::string xml, const std::vector<std::string>& links) {
  for (const std::string& l : links) {
    std::size_t b, e;
    // the link element itself (its opening tag carries name="l")
    const std::string name = "name=\"" + l + "\"";
    const std::string open = "<link " + name;
    const std::size_t lb = xml.find(open);
    if (lb == std::string::npos) throw std::runtime_error("no link " + l);
    {
      const std::size_t gt = xml.find('>', lb);
      std::size_t le = xml[gt - 1] == '/' ? gt + 1 : xml.find("</link>", gt) + 7;
      xml.erase(lb, le - lb);
    }
    while (find_element(xml, "joint", "<child link=\"" + l + "\"", b, e)) xml.erase(b, e - b);
  }
  return xml;
}

std::string add_floating_root(std::string xml, const std::string& root_link) {
  const std::size_t robot = xml.find("<robot");
  if (robot == std::string::npos) throw std::runtime_error("no <robot> element");
  const std::size_t gt = xml.find('>', robot);
  xml.insert(gt + 1,
             "\n  <link name=\"world\"/>\n  <joint name=\"root_joint\" type=\"floating\">"
             "<parent link=\"world\"/><child link=\"" +
                 root_link + "\"/></joint>\n");
  return xml;
}

}  // namespace peers
}  // namespace rodyn
