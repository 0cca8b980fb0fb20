#include "flat_geometry.h"

#include "input_error.h"

#include <limits>

namespace pscreep
{
  std::unique_ptr<FlatGeometry> create_flat_geometry(const FlatGeometryParameters &parameters)
  {
    return parameters.geometry.create();
  }

  nlohmann::json flat_geometry_json(const FlatGeometry &geometry)
  {
    return plugin_json(geometry.name(), geometry.parameters());
  }

  std::shared_ptr<const FlatGeometry> flat_geometry_from_json(const nlohmann::json &entry, const std::string &what)
  {
    if (entry.is_null()) return plugin_from_json<FlatGeometry>({{"model", "cap"}}, "Flat geometry", what);
    return plugin_from_json<FlatGeometry>(entry, "Flat geometry", what + ": flat_geometry");
  }

  double flat_geometry_parameter(const FlatGeometry &geometry, const std::string &entry)
  {
    for (const auto &[name, value] : geometry.parameters())
      if (name == entry) return value;
    return std::numeric_limits<double>::quiet_NaN();
  }

  std::shared_ptr<const FlatGeometry> flat_geometry_with(const FlatGeometry &geometry, const std::string &entry,
                                                         double value)
  {
    nlohmann::json j = flat_geometry_json(geometry);
    j[plugin_json_key(entry)] = value;
    return flat_geometry_from_json(j, "flat geometry '" + geometry.name() + "' with " + entry);
  }

  const FlatGeometry &default_flat_geometry()
  {
    static const std::unique_ptr<FlatGeometry> geometry = [] {
      FlatGeometryParameters parameters;
      dealii::ParameterHandler prm;
      parameters.add_parameters(prm);
      return create_flat_geometry(parameters);
    }();
    return *geometry;
  }

  std::shared_ptr<const FlatGeometry> run_flat_geometry(const FlatGeometryParameters &parameters,
                                                        const std::shared_ptr<const FlatGeometry> &law_geometry,
                                                        const std::string &law_source)
  {
    std::shared_ptr<const FlatGeometry> input = create_flat_geometry(parameters);
    if (!law_geometry) return input;
    if (parameters.is_default()) return law_geometry;
    if (input->description() != law_geometry->description())
      throw InputError("'Flat geometry' (" + input->description() + ") contradicts the geometry the rate law of " +
                       law_source + " was fitted with (" + law_geometry->description() +
                       "); leave 'Flat geometry/Model' at its default (auto) to use the law's");
    return input;
  }
}  // namespace pscreep
