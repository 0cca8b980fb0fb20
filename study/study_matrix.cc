#include "study_matrix.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/physical_ranges.h"

#include <algorithm>
#include <sstream>

namespace pscreep::study
{
  namespace
  {
    using dealii::ParameterHandler;

    void require_distinct(const NumberList &list, const std::string &entry, const std::string &name)
    {
      list.check("Study/" + entry);
      const std::vector<double> &v = list.values;
      for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t k = 0; k < i; ++k)
          if (format_number(v[i]) == format_number(v[k]))
            throw InputError("Study/" + entry + ": the " + name + " " + format_number(v[i]) +
                             " is listed twice (values equal to 6 significant digits are one run)");
    }
  }  // namespace

  std::string StudyRun::name() const
  {
    std::ostringstream s;
    s << geometry << "_fr" << format_number(retardation) << "_T" << format_number(temperature) << "_p"
      << format_number(pressure / 1e6) << "MPa_r" << format_number(radius / 1e-6) << "um";
    return s.str();
  }

  void StudyMatrixParameters::add_parameters(ParameterHandler &prm)
  {
    using dealii::Patterns::Anything;
    prm.enter_subsection("Study");
    add_parameter(prm, "Geometries", geometry_list, "-",
                  "3d: `pscreep aggregate` creep of the prepared pack (isostatic); 3d_oedometric, 3d_triaxial: the "
                  "same on that Loading/Path; 1d_*: `pscreep chain` in that loading mode.",
                  dealii::Patterns::MultipleSelection("3d|3d_oedometric|3d_triaxial|1d_isostatic|1d_oedometric"));
    add_parameter(prm, "Reference temperature", reference_temperature, "K",
                  "T of the pressure and grain-size series (and of the reference run).", dealii::Patterns::Double(0.));
    add_parameter(prm, "Reference pressure", reference_pressure, "Pa",
                  "p of the temperature and grain-size series: p_c (3d, 1d_isostatic), p_x (1d_oedometric), sigma_v "
                  "(3d_oedometric) or sigma_3 (3d_triaxial).",
                  dealii::Patterns::Double(0.));
    add_parameter(prm, "Temperatures", temperatures, "K",
                  "Temperature series at the reference pressure (may be empty).", Anything());
    add_parameter(prm, "Pressures", pressures, "Pa", "Pressure series at the reference temperature (may be empty).",
                  Anything());
    add_parameter(prm, "Film retardations", retardations, "-", "Every series is run at each f_r.", Anything());
    add_parameter(prm, "Mean radii", radii, "m",
                  "Grain-size series at the reference T and p (may be empty). 3d: Pack/Grain size scaling = "
                  "radius / Pack/Mean radius; chains: Chain/Grain radius = radius, flats scaled alike.",
                  Anything());
    prm.leave_subsection();
  }

  std::vector<std::string> StudyMatrixParameters::geometries() const
  {
    std::vector<std::string> names;
    for (const std::string &g : split_list(geometry_list))
      if (!g.empty() && std::find(names.begin(), names.end(), g) == names.end()) names.push_back(g);
    return names;
  }

  void StudyMatrixParameters::validate() const
  {
    require_distinct(temperatures, "Temperatures", "temperature");
    require_distinct(pressures, "Pressures", "pressure");
    require_distinct(retardations, "Film retardations", "film retardation");
    require_distinct(radii, "Mean radii", "radius");
    if (geometries().empty())
      throw InputError("Study/Geometries is empty: name at least one of 3d, 3d_oedometric, 3d_triaxial, "
                       "1d_isostatic, 1d_oedometric");
    const std::vector<std::string> items = split_list(geometry_list);
    for (std::size_t i = 0; i < items.size(); ++i)
      {
        if (items[i].empty())
          throw InputError("parameter 'Study/Geometries': empty item in the list '" + geometry_list + "'");
        if (std::find(items.begin(), items.begin() + i, items[i]) != items.begin() + i)
          throw InputError("parameter 'Study/Geometries': '" + items[i] + "' is listed twice");
      }
    if (retardations.empty()) throw InputError("Study/Film retardations is empty: give at least one f_r");
    require_temperature("Study/Reference temperature", reference_temperature);
    require_pressure("Study/Reference pressure", reference_pressure);
    for (double T : temperatures) require_temperature("Study/Temperatures", T);
    for (double p : pressures) require_pressure("Study/Pressures", p);
    for (double fr : retardations) require_retardation("Study/Film retardations", fr);
    for (double r : radii) require_grain_radius("Study/Mean radii", r);
  }

  std::vector<StudyRun> study_matrix(const StudyMatrixParameters &s, double reference_radius_3d,
                                     double reference_radius_chain)
  {
    std::vector<StudyRun> runs;
    auto add = [&](const std::string &g, double T, double p, double fr, double r) {
      const StudyRun run{g, T, p, fr, r, 0.};
      for (const StudyRun &other : runs)
        if (other.name() == run.name()) return;
      runs.push_back(run);
    };
    for (const std::string &g : s.geometries())
      for (const double fr : s.retardations)
        {
          const double r0 = g.rfind("3d", 0) == 0 ? reference_radius_3d : reference_radius_chain;
          add(g, s.reference_temperature, s.reference_pressure, fr, r0);
          for (const double T : s.temperatures) add(g, T, s.reference_pressure, fr, r0);
          for (const double p : s.pressures) add(g, s.reference_temperature, p, fr, r0);
          for (const double r : s.radii) add(g, s.reference_temperature, s.reference_pressure, fr, r);
        }
    return runs;
  }
}  // namespace pscreep::study
