# nmg_fastddsgen(TARGET name IDL files...): runs fastddsgen at build time and
# builds the generated type support into a static library. Nothing generated
# is committed; the output lives in the build tree.
find_program(FASTDDSGEN_EXECUTABLE fastddsgen REQUIRED)

function(nmg_fastddsgen)
  cmake_parse_arguments(ARG "" "TARGET" "IDL" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(sources)
  foreach(idl ${ARG_IDL})
    get_filename_component(stem ${idl} NAME_WE)
    set(gen ${out_dir}/${stem}.cxx ${out_dir}/${stem}PubSubTypes.cxx)
    add_custom_command(
      OUTPUT ${gen}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
      # -t: its preprocessed copy of the IDL goes into the build tree, not /tmp
      COMMAND ${FASTDDSGEN_EXECUTABLE} -replace -t ${out_dir} -d ${out_dir} ${idl}
      DEPENDS ${idl}
      COMMENT "fastddsgen ${stem}.idl"
      VERBATIM)
    list(APPEND sources ${gen})
  endforeach()
  add_library(${ARG_TARGET} STATIC ${sources})
  target_include_directories(${ARG_TARGET} SYSTEM PUBLIC ${out_dir})
  target_link_libraries(${ARG_TARGET} PUBLIC fastrtps fastcdr)
  set_target_properties(${ARG_TARGET} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
