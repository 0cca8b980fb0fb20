#include "flat_geometry.h"

#include "input_error.h"

namespace pscreep
{
  std::unique_ptr<FlatGeometry> create_flat_geometry(const FlatGeometryParameters &parameters)
  {
    return parameters.geometry.create();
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
                       "); leave 'Flat geometry/Model' at its default to use the law's");
    return input;
  }
}  // namespace pscreep
