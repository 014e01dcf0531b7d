#include "profile_csv.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include "option_error.hpp"

namespace roughsphere::cli {

namespace fs = std::filesystem;

void check_profile_target(const std::string& path, bool force) {
  const fs::path p(path);
  std::error_code ec;
  if (fs::exists(p, ec) && !force)
    throw OptionError("--profile", "'" + path + "' exists: pass --force to overwrite it");
  if (fs::is_directory(p, ec))
    throw OptionError("--profile", "'" + path + "' is a directory");
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec))
    throw OptionError("--profile", "folder '" + dir.string() + "' does not exist");
}

void write_profile_csv(const std::string& path, const RadialProfiles& pr, bool force) {
  check_profile_target(path, force);
  struct Column {
    const char* header;
    const std::vector<double>* values;
  };
  std::vector<Column> cols{{"r [m]", &pr.r_m},         {"P [Pa]", &pr.P_Pa},
                           {"w_b [m]", &pr.omega_b_m}, {"Y [m]", &pr.Y_m},
                           {"lambda [-]", &pr.lambda}};
  if (pr.has_microhardness) {
    cols.push_back({"H_mic [Pa]", &pr.H_mic_Pa});
    cols.push_back({"a_s [m]", &pr.a_s_m});
  }
  if (pr.has_real_area) cols.push_back({"A_r/A_a [-]", &pr.real_area_ratio});

  const fs::path target(path);
  const fs::path temp = target.string() + fmt::format(".tmp-{}", static_cast<long>(::getpid()));
  {
    std::ofstream out(temp);
    if (!out) throw OptionError("--profile", "cannot write '" + temp.string() + "'");
    for (std::size_t c = 0; c < cols.size(); ++c) out << (c ? "," : "") << cols[c].header;
    out << '\n';
    for (std::size_t i = 0; i < pr.r_m.size(); ++i) {
      for (std::size_t c = 0; c < cols.size(); ++c)
        out << (c ? "," : "") << fmt::format("{:.17g}", (*cols[c].values)[i]);
      out << '\n';
    }
    out.flush();
    if (!out) {
      out.close();
      std::remove(temp.c_str());
      throw OptionError("--profile", "writing '" + temp.string() + "' failed");
    }
  }
  // Checked again just before the rename: the file may have appeared while the model ran.
  std::error_code ec;
  if (!force && fs::exists(target, ec)) {
    std::remove(temp.c_str());
    throw OptionError("--profile", "'" + path + "' appeared while solving: pass --force to overwrite it");
  }
  fs::rename(temp, target, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw OptionError("--profile", "cannot rename to '" + path + "': " + ec.message());
  }
}

}  // namespace roughsphere::cli
