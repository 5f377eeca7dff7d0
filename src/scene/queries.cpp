#include <cstdio>
#include <fstream>
#include <sstream>

#include "regrip/io/yaml_reader.hpp"
#include "regrip/scene/keyframes.hpp"

namespace regrip::scene {

std::vector<KeyframeChain> loadQueries(const std::filesystem::path& file) {
  const auto top = io::Reader::loadFile(file.string());
  top.onlyKeys({"format", "chains"});
  const std::string f = top["format"].string();
  if (f != "regrip-queries/1")
    top["format"].fail("unsupported format '" + f + "' (this regrip reads 'regrip-queries/1')");
  std::vector<KeyframeChain> out;
  const auto chains = top["chains"];
  for (std::size_t i = 0; i < chains.size(); ++i) {
    chains[i].onlyKeys({"name", "frames"});
    KeyframeChain c;
    c.name = chains[i]["name"].string();
    const auto frames = chains[i]["frames"];
    for (std::size_t k = 0; k < frames.size(); ++k) c.frames.push_back(frames[k].pose());
    if (c.frames.size() < 2) frames.fail("a chain needs at least two frames");
    out.push_back(std::move(c));
  }
  return out;
}

void writeQueries(const std::filesystem::path& file, const std::vector<KeyframeChain>& chains,
                  const std::string& header_comment) {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(file.string(), "", "cannot write queries file");
    std::istringstream hc(header_comment);
    for (std::string line; std::getline(hc, line);) out << "# " << line << "\n";
    out << "format: regrip-queries/1\nchains:\n";
    char buf[256];
    for (const auto& c : chains) {
      out << "  - name: " << c.name << "\n    frames:\n";
      for (const auto& X : c.frames) {
        std::snprintf(buf, sizeof buf, "      - {p: [%.9f, %.9f, %.9f], q: [%.9f, %.9f, %.9f, %.9f]}\n", X.p.x(),
                      X.p.y(), X.p.z(), X.q.w(), X.q.x(), X.q.y(), X.q.z());
        out << buf;
      }
    }
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace regrip::scene
