// pscreep_export_cloud: writes the loose random cloud of generate_random_pack() to a CSV, so
// another DEM code (scripts/yade_compare.sh runs Yade) starts from exactly the same spheres.
//
//   pscreep_export_cloud <n> <seed> <mean radius [m]> <radius std [m]> <initial porosity> <out.csv>
//
// Output: a header line "# box_side_m = L, n = ..., seed = ...", the column line "x,y,z,r" and
// one line per sphere (SI units, 17 significant digits). The box is [0, L]^3.
#include "../aggregate_dem/sphere_pack.h"
#include "../common/input_error.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

namespace
{
  double parse_number(const char *text, const std::string &name)
  {
    char *end = nullptr;
    const double v = std::strtod(text, &end);
    if (end == text || *end != '\0')
      throw pscreep::InputError("argument '" + name + "' = '" + text + "' is not a number");
    return v;
  }

  void write_cloud(const pscreep::aggregate_dem::SpherePack &pack, const pscreep::aggregate_dem::PackParameters &s,
                   const std::string &file)
  {
    std::ofstream out(file);
    if (!out) throw pscreep::InputError("cannot write '" + file + "'");
    out << std::setprecision(17);
    out << "# box_side_m = " << pack.box[0] << ", n = " << pack.size() << ", seed = " << s.seed
        << ", mean_radius_m = " << s.mean_radius << ", radius_std_m = " << s.radius_std
        << ", initial_porosity = " << s.initial_porosity << "\n";
    out << "x,y,z,r\n";
    for (std::size_t i = 0; i < pack.size(); ++i)
      out << pack.position[i][0] << ',' << pack.position[i][1] << ',' << pack.position[i][2] << ',' << pack.radius[i]
          << '\n';
    if (!out) throw pscreep::InputError("writing '" + file + "' failed");
  }
}  // namespace

int main(int argc, char **argv)
{
  if (argc != 7)
    {
      std::cerr << "usage: pscreep_export_cloud <n> <seed> <mean radius [m]> <radius std [m]> "
                   "<initial porosity> <out.csv>\n";
      return 2;
    }
  try
    {
      pscreep::aggregate_dem::PackParameters s;
      const double n = parse_number(argv[1], "n"), seed = parse_number(argv[2], "seed");
      if (!(n >= 1. && n < 1e8 && n == static_cast<unsigned int>(n)))
        throw pscreep::InputError(std::string("argument 'n' = ") + argv[1] + " must be a positive integer");
      if (!(seed >= 0. && seed < 1e18 && seed == static_cast<double>(static_cast<std::uint64_t>(seed))))
        throw pscreep::InputError(std::string("argument 'seed' = ") + argv[2] + " must be an integer >= 0");
      s.n_spheres = static_cast<unsigned int>(n);
      s.seed = static_cast<std::uint64_t>(seed);
      s.mean_radius = parse_number(argv[3], "mean radius");
      s.radius_std = parse_number(argv[4], "radius std");
      s.initial_porosity = parse_number(argv[5], "initial porosity");
      const pscreep::aggregate_dem::SpherePack pack = pscreep::aggregate_dem::generate_random_pack(s);
      write_cloud(pack, s, argv[6]);
      std::cerr << "pscreep_export_cloud: " << pack.size() << " spheres, L = " << pack.box[0] << " m -> " << argv[6]
                << "\n";
      return 0;
    }
  catch (const std::exception &e)
    {
      std::cerr << "pscreep_export_cloud: error: " << e.what() << "\n";
      return 2;
    }
}
