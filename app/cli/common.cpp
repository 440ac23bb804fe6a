#include "app/cli/common.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/lab/data_dir.h"

namespace cli {

void fail(const std::string& message, int code) {
  std::fprintf(stderr, "rlpr-lab: %s\n", message.c_str());
  throw CLI::RuntimeError(code);
}

void parsePose(const std::string& text, const std::string& flag, double& x, double& y,
               double& thetaDeg) {
  std::stringstream ss(text);
  std::string part;
  double v[3];
  int n = 0;
  while (std::getline(ss, part, ',')) {
    if (n == 3) fail(flag + ": expected X,Y,THETA (three numbers), got '" + text + "'");
    try {
      size_t used = 0;
      v[n] = std::stod(part, &used);
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      fail(flag + ": '" + part + "' is not a number in '" + text + "'");
    }
    ++n;
  }
  if (n != 3) fail(flag + ": expected X,Y,THETA (three numbers), got '" + text + "'");
  x = v[0];
  y = v[1];
  thetaDeg = v[2];
}

std::string defaultMapPath() { return lab::resolveDataPath("maps/office.json"); }

}  // namespace cli
