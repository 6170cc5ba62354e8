# The program a person runs: one executable, one verb per job. What the verbs share and the
# tests check on their own (the study's design and questionnaire) is a library.
add_library(fa_app STATIC
  app_environment.cpp
  desktop_session_choice.cpp
  dropout_watch.cpp
  embodiment_exercises.cpp
  exercise_run.cpp
  exercise_scene.cpp
  exercising_user_devices.cpp
  questionnaire.cpp
  session_pictures.cpp
  session_with_profile.cpp
  guided_session.cpp
  live_calibration.cpp
  simulated_user_devices.cpp
  study_session.cpp
  study_run.cpp
  study_design.cpp
  xr_chooser.cpp
  xr_panel_pointer.cpp
  xr_profile_start.cpp
)
target_include_directories(fa_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fa_app PUBLIC fa_render fa_engine fa_calibration)

add_executable(fitted-avatars
  arguments.cpp
  desktop_adjustment_panel.cpp
  desktop_chooser.cpp
  desktop_panel.cpp
  desktop_session.cpp
  desktop_session_state.cpp
  desktop_study.cpp
  desktop_window.cpp
  questionnaire_panel.cpp
  evaluation_report.cpp
  main.cpp
  verb_adjust.cpp
  verb_export.cpp
  verb_animate.cpp
  vmc_option.cpp
  vmc_session_stream.cpp
  verb_calibrate.cpp
  verb_evaluate.cpp
  verb_make_avatar.cpp
  verb_render.cpp
  verb_session.cpp
  verb_simulate.cpp
  verb_study.cpp
  xr_exercises.cpp
  xr_headset.cpp
  xr_session.cpp
  xr_session_scene.cpp
  xr_study.cpp
  xr_chooser_panel.cpp
  xr_questionnaire.cpp
  panel_ui.cpp
  guide_text.cpp
  xr_spectator.cpp
)
target_include_directories(fitted-avatars PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fitted-avatars PRIVATE fa_app fa_render_xr fa_render_window fa_render fa_engine fa_xr fa_calibration
                                             fa::json fa::glfw fa::imgui)
# The simulator runtime and its manifest live beside the executable; build them with it.
add_dependencies(fitted-avatars fitted-avatars-simulator)

# The seed paper's ten avatars (section 4.1), made by the program itself at build time into the
# build tree, never the source tree.
set(FA_AVATAR_PRESETS SA_male N_SA_male W_SA_male L_LA_male S_LA_male
                      SA_female N_SA_female W_SA_female L_LA_female S_LA_female)
set(FA_PRESET_AVATAR_DIR ${CMAKE_BINARY_DIR}/assets/avatars)
# FA_PRESET_MAKER: another build's fitted-avatars, of the same source, makes them instead. The
# sanitizer stage of tests/run.sh passes the Release build's: making the ten under ASan took 45 s
# of CPU time, and the same maker still runs under ASan in the tests (make-avatar with a
# proportions file, Presets/Meshed, Presets.TheBuiltGlbGivesTheSameAvatarAsMakingItAnew).
# They are still made after this build's fitted-avatars is linked: a preset is loaded from its
# .glb only where the file is newer than that executable (avatar_source.cpp), so that a change to
# the procedural code, which relinks it, makes them again. The maker must be built from the same
# source first, as tests/run.sh does.
set(FA_PRESET_MAKER "" CACHE FILEPATH "A fitted-avatars executable that makes the preset .glb (default: this build's)")
if(FA_PRESET_MAKER)
  set(preset_maker ${FA_PRESET_MAKER})
  set(preset_maker_depends ${FA_PRESET_MAKER} fitted-avatars)
else()
  set(preset_maker fitted-avatars)
  set(preset_maker_depends fitted-avatars)
endif()
set(preset_files)
foreach(preset IN LISTS FA_AVATAR_PRESETS)
  set(glb ${FA_PRESET_AVATAR_DIR}/${preset}.glb)
  add_custom_command(
    OUTPUT ${glb}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FA_PRESET_AVATAR_DIR}
    COMMAND ${preset_maker} make-avatar --preset ${preset} --out ${glb}
    DEPENDS ${preset_maker_depends}
    COMMENT "make-avatar ${preset}"
    VERBATIM)
  list(APPEND preset_files ${glb})
endforeach()
add_custom_target(preset-avatars ALL DEPENDS ${preset_files})
set(FA_PRESET_AVATAR_FILES ${preset_files} CACHE INTERNAL "the ten preset avatars made at build time")
# xr_headset.cpp, xr_session.cpp and xr_study.cpp fill OpenXR structures as the spec's samples do (XrFoo info{XR_TYPE_FOO}).
set_source_files_properties(xr_headset.cpp xr_session.cpp xr_study.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
# Vulkan's structures aggregate-initialised in part (VkClearAttachment and the like).
set_source_files_properties(desktop_session.cpp PROPERTIES COMPILE_OPTIONS -Wno-missing-field-initializers)
