# Example programs, each a C99 host of the public interface.
function(gg_add_example name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE granulargas m)
  target_compile_options(${name} PRIVATE ${GG_WARNINGS})
endfunction()

gg_add_example(gg_first first.c)                          # the first program (README, main page)
gg_add_example(gg_fig1 fig1_steady_energy.c)              # the main job: Fig. 1
gg_add_example(gg_rotation_policies rotation_policies.c)  # collision rates per rotation policy
gg_add_example(gg_fig4_fig10 fig4_fig10_dissipation.c)    # Figs. 4 and 10: alpha, mu, Delta
gg_add_example(gg_fig5 fig5_velocity.c)                   # Fig. 5: velocity distribution, a2
gg_add_example(gg_fig6 fig6_temperature_scaling.c)        # Fig. 6: T_g against zeta
gg_add_example(gg_tracer_diffusion tracer_diffusion.c)    # Fig. 11: tracers, COM drift
gg_add_example(gg_paper_figures paper_figures.c)        # data behind docs/figures

# The scenarios every binding reproduces (bindings/reference): their output is
# what the bindings' tests compare their own with.
gg_add_example(gg_reference_scenario ${PROJECT_SOURCE_DIR}/bindings/reference/reference_scenario.c)
# The second one: a driven binary mixture of rough disks, collision records
# and the species measurement (bindings/reference/reference_mixture.c).
gg_add_example(gg_reference_mixture ${PROJECT_SOURCE_DIR}/bindings/reference/reference_mixture.c)
