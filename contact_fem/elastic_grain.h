// The elastic body of one grain contact: the half of a sphere of radius R next to the
// contact, axisymmetric small-strain linear elasticity in (r, z) (step-8 style, with the
// hoop strain u_r/r and the 2 pi r weight).
//
//   z = R   mid-plane: u_z = -d (the rigid approach d of the grain), u_r free (frictionless)
//   r = 0   axis of symmetry: u_r = 0
//   lower spherical surface z = R - sqrt(R^2 - r^2): free, except where it touches the plane z = 0
//
// The body is linear and the mesh fixed, so the stiffness is factored once and the contact
// problem is reduced to the surface: surface_compliance()(i, j) is the upward displacement of
// candidate node i (mid-plane held fixed) under a unit upward nodal force at candidate node j.
// Changing the contact profile (part 2: the dissolved surface) changes only the gap, never
// this matrix, unless the mesh is asked to follow the dissolved surface
// (follow_dissolved_surface: the compliance of the truncated grain, through MappingQEulerian).
#pragma once

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/fe/mapping_q_eulerian.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace pscreep
{
  namespace contact_fem
  {
    /// Geometric refinement toward the potential contact zone {r <= zone_radius} of the lower
    /// surface: a cell is refined while its size exceeds
    ///   surface_element_size + grading * (distance of its centre to the zone).
    struct MeshRefinement
    {
      unsigned int global_refinements = 2;
      double zone_radius = 0.;           // m, candidate contact nodes lie in r <= zone_radius
      double surface_element_size = 0.;  // m, element size along the zone
      double grading = 0.4;              // -, growth of the element size with distance
      unsigned int max_refinement_cycles = 30;

      /// Throws InputError unless the settings can describe a mesh of a grain of radius R.
      void validate(double grain_radius) const;
    };

    /// Height above its lowest point of a sphere of radius R at distance r from the axis,
    /// R - sqrt(R^2 - r^2) (written without cancellation), m.
    double sphere_cap_height(double R, double r);

    /// `grain_radius` is the radius of the elastic body. It is the grain radius R, except in
    /// the half-space verification (body radius >> R, profile of the sphere R as data).
    class ElasticGrain
    {
    public:
      ElasticGrain(double grain_radius, double youngs_modulus, double poisson_ratio, const MeshRefinement &mesh);

      /// Mesh, DoFs, stiffness, factorisation and surface compliance (the expensive part).
      void run();

      double grain_radius() const { return radius; }
      const MeshRefinement &mesh_refinement() const { return mesh; }
      /// Radii of the candidate contact nodes, increasing from r = 0, m.
      const std::vector<double> &node_radii() const { return candidate_radius; }
      /// Lumped projected area of each candidate node, integral of phi_i 2 pi r dr, m^2.
      const std::vector<double> &node_areas() const { return candidate_area; }
      /// Surface compliance, m/N (symmetric positive definite).
      const Eigen::MatrixXd &surface_compliance() const { return compliance; }
      /// Height of the spherical mesh surface above its lowest point, m.
      double sphere_height(double r) const { return sphere_cap_height(radius, r); }

      /// The body becomes the dissolved grain: its lower surface rises by `dissolved` (m, at the
      /// candidate nodes; 0 beyond them), the shift fading out as (1 - depth / zone radius)^2
      /// into the body, and the stiffness, its factorisation and the surface compliance are
      /// recomputed on that shape (a MappingQEulerian of the mesh). All zeros: the sphere again.
      void follow_dissolved_surface(const std::vector<double> &dissolved);

      unsigned int n_cells() const;
      unsigned int n_dofs() const;
      /// Seconds spent in run() and every follow_dissolved_surface(): mesh + assembly,
      /// factorisation, compliance.
      double setup_seconds = 0., factorization_seconds = 0., compliance_seconds = 0.;

      /// Displacement field for upward nodal contact forces f (N, at the candidate nodes) and
      /// the rigid approach d (m): u = -d e_z + K^-1 F(f).
      void displacement_field(const std::vector<double> &nodal_force, double approach,
                              dealii::Vector<double> &displacement) const;
      /// VTU of displacement, stresses (sigma_rr, sigma_zz, sigma_tt, sigma_rz, von Mises).
      void output_results(const std::vector<double> &nodal_force, double approach, const std::string &vtu_file) const;

    private:
      void make_grid();
      void setup_system();
      void assemble_system();
      void factorize();
      void compute_surface_compliance();
      /// Assembly on the current mapping, factorisation and surface compliance (timed).
      void build_surface_compliance();
      /// The undeformed mapping, or the one that follows the dissolved surface.
      const dealii::Mapping<2> &current_mapping() const;

      const double radius, youngs_modulus, poisson_ratio;
      const MeshRefinement mesh;

      dealii::Triangulation<2> triangulation;
      dealii::SphericalManifold<2> sphere_manifold;
      dealii::TransfiniteInterpolationManifold<2> interior_manifold;
      dealii::FESystem<2> fe;
      dealii::MappingQ<2> mapping;
      dealii::DoFHandler<2> dof_handler;
      dealii::Vector<double> surface_shift;  // of the dissolved surface, m, on dof_handler
      std::unique_ptr<dealii::MappingQEulerian<2>> dissolved_mapping;
      dealii::AffineConstraints<double> constraints;
      dealii::SparsityPattern sparsity_pattern;
      dealii::SparseMatrix<double> stiffness_matrix;
      dealii::SparseDirectUMFPACK stiffness_factorization;

      std::vector<dealii::types::global_dof_index> candidate_dof;  // u_z DoFs on the surface
      std::vector<double> candidate_radius, candidate_area;
      Eigen::MatrixXd compliance;
    };
  }  // namespace contact_fem
}  // namespace pscreep
