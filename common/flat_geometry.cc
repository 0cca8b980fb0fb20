#include "flat_geometry.h"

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
}  // namespace pscreep
