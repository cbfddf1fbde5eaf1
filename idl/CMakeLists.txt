nmg_fastddsgen(TARGET nmg_idl IDL ${CMAKE_CURRENT_SOURCE_DIR}/nmg.idl)
