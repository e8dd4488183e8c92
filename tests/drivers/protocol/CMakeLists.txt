strider_add_test(NAME test_codec_roundtrip SOURCES codec_roundtrip_test.cc
  LIBS strider_can_protocol LABELS unit can)
strider_add_test(NAME test_codec_bad_frames SOURCES codec_bad_frame_test.cc
  LIBS strider_can_protocol LABELS unit can)
strider_add_test(NAME test_codec_fuzz SOURCES codec_fuzz_test.cc ${PROJECT_SOURCE_DIR}/tests/fuzz/decode_all.cc
  LIBS strider_can_protocol LABELS unit can fuzz)
strider_add_test(NAME test_bus_load SOURCES bus_load_test.cc
  LIBS strider_can_protocol LABELS unit can)
strider_add_test(NAME test_can_dbc SOURCES dbc_test.cc
  LIBS strider_can_protocol LABELS unit can)
strider_add_test(NAME test_can_map SOURCES can_map_test.cc
  LIBS strider_can_protocol LABELS unit can)
