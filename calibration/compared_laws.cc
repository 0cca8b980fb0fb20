#include "compared_laws.h"

#include "calibrated_law.h"
#include "calibration_fit.h"
#include "calibration_parameters.h"

#include "../common/input_error.h"
#include "../common/parameters.h"
#include "../common/run_directory.h"
#include "../laws/eq7_rate_law.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace pscreep::calibration
{
  namespace
  {
    const std::string parameter = "Report/Compared laws";

    // Lower case, every run of other characters than letters and digits one '_'.
    std::string key_of(const std::string &text)
    {
      std::string key;
      for (char c : text)
        if (std::isalnum(static_cast<unsigned char>(c))) key += char(std::tolower(static_cast<unsigned char>(c)));
        else if (!key.empty() && key.back() != '_') key += '_';
      while (!key.empty() && key.back() == '_') key.pop_back();
      return key;
    }

    ComparedLawSetting law_file_setting(const std::string &entry)
    {
      ComparedLawSetting c;
      c.entry = entry;
      c.law_file = entry;
      c.key = "file_" + key_of(std::filesystem::path(entry).stem().string());
      const std::string what = "parameter '" + parameter + "': the law file '" + entry + "'";
      if (!std::filesystem::exists(entry)) throw InputError(what + " does not exist");
      try
        {
          c.law = read_fitted_law(entry);
        }
      catch (const InputError &e)
        {
          throw InputError(what + ": " + e.what());
        }
      c.geometry = c.law->flat_geometry;
      return c;
    }

    // The fixed parameters of a form, "Entry = value; Entry = value" (the text in parentheses),
    // as the keys of its JSON object (common/plugin_json.h), which checks them.
    nlohmann::json form_parameters(const std::string &text, const std::string &entry)
    {
      nlohmann::json j = nlohmann::json::object();
      std::istringstream in(text);
      for (std::string item; std::getline(in, item, ';');)
        {
          const std::size_t eq = item.find('=');
          const std::string name = trim(item.substr(0, eq)),
                            value = eq == std::string::npos ? "" : trim(item.substr(eq + 1));
          double v = 0.;
          if (name.empty() || !strict_double(value, v))
            throw InputError("parameter '" + parameter + "': '" + trim(item) + "' in '" + entry +
                             "' is no 'Entry = number'");
          j[plugin_json_key(name)] = v;
        }
      return j;
    }

    // "name (Entry = value; ...)" -> name, and the parameters as JSON keys into `j`.
    std::string split_parameters(const std::string &text, const std::string &entry, nlohmann::json &j)
    {
      const std::size_t open = text.find('(');
      if (open == std::string::npos) return text;
      if (text.back() != ')')
        throw InputError("parameter '" + parameter + "': '" + entry + "': the parameters in parentheses must end '" +
                         text.substr(0, open) + "'");
      j = form_parameters(text.substr(open + 1, text.size() - open - 2), entry);
      return trim(text.substr(0, open));
    }

    ComparedLawSetting form_setting(const std::string &entry, const FlatGeometryParameters &geometry)
    {
      ComparedLawSetting c;
      c.entry = entry;
      c.key = "fit_" + key_of(entry);
      const std::size_t with = entry.find(" with ");
      nlohmann::json law = nlohmann::json::object();
      const std::string form = split_parameters(trim(entry.substr(0, with)), entry, law);
      if (!RateLawRegistry::instance().entries().count(form))
        {
          std::string names;
          for (const auto &e : RateLawRegistry::instance().entries()) names += (names.empty() ? "" : ", ") + e.first;
          throw InputError("parameter '" + parameter + "': '" + form + "' in '" + entry + "' is no Rate law/Model (" +
                           names + ") and no law file (*.json)");
        }
      law["model"] = form;
      if (form != laws::Eq7RateLaw::registered_name || law.size() > 1)
        c.law = rate_law_from_json(law, "parameter '" + parameter + "'");
      if (with != std::string::npos)
        {
          nlohmann::json fixed = nlohmann::json::object();
          const std::string name = split_parameters(trim(entry.substr(with + 6)), entry, fixed);
          if (!geometry.geometry.has(name))
            throw InputError("parameter '" + parameter + "': '" + name + "' in '" + entry +
                             "' is no Flat geometry/Model");
          c.geometry = geometry.geometry.create(name);
          if (!fixed.empty())
            {
              nlohmann::json g = flat_geometry_json(*c.geometry);  // the section's parameters, then these
              g.update(fixed);
              c.geometry = flat_geometry_from_json(g, "parameter '" + parameter + "'");
            }
        }
      return c;
    }

    // The run's fit with the form and the geometry of `c` (the flat fraction fitted too if the
    // run fits it and the geometry has one).
    CalibrationParameters fit_settings(CalibrationParameters s, const ComparedLawSetting &c)
    {
      s.fit.law = c.law;
      if (c.geometry) s.geometry = c.geometry;
      const double phi = flat_geometry_parameter(s.flat_geometry(), "Flat fraction");
      s.fit.fit_flat_fraction = s.fit.fit_flat_fraction && !std::isnan(phi);
      if (s.fit.fit_flat_fraction) s.fit.flat_fraction_start = phi;
      return s;
    }

    ReportedLaw fitted_law(const CalibrationParameters &settings, const ComparedLawSetting &c,
                           const std::vector<ContactRunSeries> &series, const std::string &law_directory,
                           nlohmann::json provenance)
    {
      const CalibrationParameters s = fit_settings(settings, c);
      const CalibrationFit calibration = fit_calibration(s, series);
      const std::vector<ContactRunSeries> fitted(series.begin(), series.begin() + s.cases.size());
      provenance["report_entry"] = c.entry;
      std::filesystem::create_directories(law_directory);
      const std::string file = (std::filesystem::path(law_directory) / (c.key + ".json")).string();
      atomic_write_text(
        file,
        calibrated_law_json(calibration.fit, covered_ranges(s.cases, fitted), provenance, s.flat_geometry()).dump(2) +
          "\n");
      ReportedLaw law;
      law.key = c.key;
      law.law = read_fitted_law(file);
      law.geometry = law.law->flat_geometry;
      const Eq7FitResult &fit = calibration.fit;
      law.about = {{"origin", "fitted: " + c.entry},
                   {"law_file", file},
                   {"residuals", {{"quantity", fit.residual_quantity}, {"rms", fit.rms_residual}}}};
      for (const auto &[entry, value] : fit.coefficients) law.about["coefficients"][plugin_json_key(entry)] = value;
      for (const auto &[entry, error] : fit.coefficient_errors)
        law.about["standard_errors"][plugin_json_key(entry)] = error;
      if (fit.flat_fraction > 0.)
        law.about["flat_fraction"] = {{"value", fit.flat_fraction}, {"standard_error", fit.flat_fraction_error}};
      std::cerr << "pscreep report: compared law " << c.key << ": " << law.law->description() << " (rms residual "
                << fit.rms_residual << "); law in " << file << "\n";
      return law;
    }
  }  // namespace

  std::vector<ComparedLawSetting> compared_law_settings(const std::string &list, const FlatGeometryParameters &geometry)
  {
    std::vector<ComparedLawSetting> out;
    for (const std::string &entry : split_list(list))
      {
        if (entry.empty()) continue;
        const bool file = std::filesystem::path(entry).extension() == ".json";
        out.push_back(file ? law_file_setting(entry) : form_setting(entry, geometry));
        for (std::size_t i = 0; i + 1 < out.size(); ++i)
          if (out[i].key == out.back().key)
            throw InputError("parameter '" + parameter + "': '" + out[i].entry + "' and '" + entry +
                             "' have the same name in the report (" + out.back().key + ")");
      }
    return out;
  }

  std::vector<ReportedLaw> compared_laws(const CalibrationParameters &settings,
                                         const std::vector<ContactRunSeries> &series, const std::string &law_directory,
                                         const nlohmann::json &provenance)
  {
    std::vector<ReportedLaw> out;
    for (const ComparedLawSetting &c : settings.compared_laws)
      if (c.law_file.empty()) out.push_back(fitted_law(settings, c, series, law_directory, provenance));
      else out.push_back({c.key, c.law, c.geometry, {{"origin", "law file"}, {"law_file", c.law_file}}});
    return out;
  }
}  // namespace pscreep::calibration
