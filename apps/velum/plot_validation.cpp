#include "plot_validation.hpp"

#include "velum/sim/validation_data.hpp"

#include <fmt/format.h>

#include <cstdlib>

namespace velum::app {

namespace fs = std::filesystem;

void plot_validation(const fs::path& report_dir, bool quick,
                     const std::vector<std::string>& cases) {
  const fs::path scripts = sim::installed_scripts_dir();
  const fs::path script = scripts / "plot_validation.py";
  if (scripts.empty() || !fs::exists(script) || !fs::exists("/usr/bin/python3") || cases.empty())
    return;
  // Quoted for the shell; case names are registry names ([a-z0-9-]) and paths are the user's.
  auto quote = [](const std::string& s) {
    std::string q(1, '\'');
    for (char c : s) {
      if (c == '\'')
        q.append("'\\''");
      else
        q.push_back(c);
    }
    q.push_back('\'');
    return q;
  };
  std::string cmd =
      fmt::format("/usr/bin/python3 {} {} {}", quote(script.string()),
                  quote((report_dir / "validation").string()), quick ? "quick" : "full");
  for (const auto& n : cases) {
    cmd.push_back(' ');
    cmd += quote(n);
  }
  if (std::system((cmd + " > /dev/null").c_str()) == 0)
    fmt::print("plots: {}/<case>{}-checks.png\n", (report_dir / "validation").string(),
               quick ? "-quick" : "");
  else
    fmt::print("plots: not written (needs /usr/bin/python3 with matplotlib)\n");
}

} // namespace velum::app
