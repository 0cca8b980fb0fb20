# The finite-element solver of one axisymmetric grain contact (deal.II). Depends on common/ and the laws.
add_library(pscreep_contact_fem STATIC
  elastic_grain.cc surface_profile.cc surface_contact.cc contact_setup.cc
  elastic_contact.cc film_diffusion.cc evolution_parameters.cc step_controller.cc contact_evolution.cc
  contact_command.cc)
target_link_libraries(pscreep_contact_fem PUBLIC ${PSCREEP_LAWS} pscreep_common Eigen3::Eigen)
pscreep_setup_target(pscreep_contact_fem)
