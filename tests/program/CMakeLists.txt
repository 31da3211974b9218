# Tests of the granulargas program (programs/granulargas), run by CTest.
# Scripts use Debian's /usr/bin/python3 (python3-numpy, python3-h5py), also for the
# program's own figures and report (GRANULARGAS_PYTHON), and
# hdf5-tools, which the README's first command installs.
set(GG_PY /usr/bin/python3)
set(GG_EXE $<TARGET_FILE:granulargas_program>)
set(here ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(library_numbers library_numbers.c)
target_link_libraries(library_numbers PRIVATE granulargas m)
target_compile_options(library_numbers PRIVATE ${GG_WARNINGS})

function(gg_program_test name)
  add_test(NAME ${name} COMMAND ${ARGN})
  set_tests_properties(${name} PROPERTIES LABELS "program" TIMEOUT 300
                       ENVIRONMENT "GRANULARGAS_PYTHON=${GG_PY}")
endfunction()

gg_program_test(program_library_numbers ${GG_PY} ${here}/check_library_numbers.py ${GG_EXE}
                $<TARGET_FILE:library_numbers> ${here}/scenes/library.toml)
gg_program_test(program_bad_scenes ${GG_PY} ${here}/check_bad_scenes.py ${GG_EXE})
gg_program_test(program_hostile_input ${GG_PY} ${here}/check_hostile_input.py ${GG_EXE} ${GG_SANITIZE})
gg_program_test(program_output_folder ${GG_PY} ${here}/check_output_folder.py ${GG_EXE})
# A full disk: a 2 MB tmpfs, which needs root to mount (CI runs as root);
# skipped elsewhere.
gg_program_test(program_full_disk ${GG_PY} ${here}/check_full_disk.py ${GG_EXE})
set_tests_properties(program_full_disk PROPERTIES SKIP_RETURN_CODE 77)
gg_program_test(program_resume ${GG_PY} ${here}/check_resume.py ${GG_EXE} ${here}/scenes/resume.toml)
gg_program_test(program_resume_walls ${GG_PY} ${here}/check_resume.py ${GG_EXE} ${here}/scenes/resume_walls.toml)
gg_program_test(program_resume_shear ${GG_PY} ${here}/check_resume.py ${GG_EXE} ${here}/scenes/resume_shear.toml)
gg_program_test(program_mixtures ${GG_PY} ${here}/check_mixtures.py ${GG_EXE} ${here}/scenes/mixture.toml
                ${PROJECT_SOURCE_DIR}/programs/granulargas/examples)
gg_program_test(program_walls ${GG_PY} ${here}/check_walls.py ${GG_EXE}
                ${PROJECT_SOURCE_DIR}/programs/granulargas/examples)
gg_program_test(program_shear ${GG_PY} ${here}/check_shear.py ${GG_EXE}
                ${PROJECT_SOURCE_DIR}/programs/granulargas/examples)
gg_program_test(program_signals ${GG_PY} ${here}/check_signals.py ${GG_EXE})
gg_program_test(program_trajectory ${GG_PY} ${here}/check_trajectory.py ${GG_EXE} ${here}/scenes/trajectory.toml)
gg_program_test(program_trajectory_mixture ${GG_PY} ${here}/check_trajectory.py ${GG_EXE}
                ${here}/scenes/trajectory_mixture.toml)
gg_program_test(program_sweep ${GG_PY} ${here}/check_sweep.py ${GG_EXE} ${here}/scenes/sweep.toml)
gg_program_test(program_cli ${GG_PY} ${here}/check_cli.py ${GG_EXE} ${PROJECT_SOURCE_DIR}/docs/program.md
                ${here}/scenes/trajectory.toml)
# The MPI sweep against the threaded one: 2 ranks, oversubscribed (CI has 2
# cores), as root when CI is (the script adds --allow-run-as-root).
if(GG_PROGRAM_MPI)
  gg_program_test(program_sweep_mpi ${GG_PY} ${here}/check_sweep.py ${GG_EXE} ${here}/scenes/sweep.toml
                  --mpi ${MPIEXEC_EXECUTABLE})
endif()

# `granulargas paper`: the --quick reproduction with its bands (about twelve
# seconds of CPU), the check that docs/reproduction.md is what the last full
# run wrote (its recorded input hash against the inputs now: the installed
# plan, the analysis, the versions), and the plans (the paper's and the
# findings') read without running.
add_test(NAME paper_quick COMMAND ${GG_PY} ${here}/check_paper_quick.py ${GG_EXE} ${CMAKE_CURRENT_BINARY_DIR})
set(GG_SHARE_BUILD $<TARGET_FILE_DIR:granulargas_program>/share/granulargas)
add_test(NAME paper_input_hash COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${GG_SHARE_BUILD}/python
         PYTHONDONTWRITEBYTECODE=1 ${GG_PY} -m granulargas_analysis.paper input-hash --plan ${GG_SHARE_BUILD}/paper/plan.toml
         --exe ${GG_EXE} --doc ${PROJECT_SOURCE_DIR}/docs/reproduction.md)
# The same for the findings (docs/reproduction/findings/results.md, which
# findings.md quotes): their plan lives in the source tree.
add_test(NAME findings_input_hash COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${GG_SHARE_BUILD}/python
         PYTHONDONTWRITEBYTECODE=1 ${GG_PY} -m granulargas_analysis.findings input-hash
         --plan ${PROJECT_SOURCE_DIR}/docs/reproduction/findings/plan.toml
         --exe ${GG_EXE} --doc ${PROJECT_SOURCE_DIR}/docs/reproduction/findings/results.md)
# The quick plan with the model perturbed (amplitude, restitution, rotation
# angle and policy, mass, Poisson kicks; about 75 s of CPU): the bands physics
# moves must fail, those it cannot move must pass.
add_test(NAME paper_perturb COMMAND ${GG_PY} ${here}/check_paper_perturb.py ${GG_EXE} ${GG_SHARE_BUILD}
         ${CMAKE_CURRENT_BINARY_DIR})
# The analysis loads the library through the binding: the build's, never an
# older one installed on the machine (a sanitizer build's cannot be loaded).
set(GG_PAPER_ENV "GRANULARGAS_PYTHON=${GG_PY}")
if(NOT GG_SANITIZE)
  list(APPEND GG_PAPER_ENV "GRANULARGAS_LIBRARY=$<TARGET_FILE:granulargas>")
endif()
set_tests_properties(paper_quick paper_input_hash findings_input_hash paper_perturb PROPERTIES LABELS "paper" TIMEOUT 600
                     ENVIRONMENT "${GG_PAPER_ENV}")
gg_program_test(program_paper_plan ${GG_PY} ${here}/check_paper_plan.py ${GG_EXE} ${PROJECT_SOURCE_DIR})
# The analysis's fits are the library's, through the binding (which a
# sanitizer build's library cannot be loaded by).
if(NOT GG_SANITIZE)
  add_test(NAME paper_analysis_fits COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${GG_SHARE_BUILD}/python
           PYTHONDONTWRITEBYTECODE=1 GRANULARGAS_LIBRARY=$<TARGET_FILE:granulargas> ${GG_PY} ${here}/check_analysis.py)
  set_tests_properties(paper_analysis_fits PROPERTIES LABELS "paper" TIMEOUT 60)
endif()
