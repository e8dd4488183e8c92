strider_add_test(NAME test_codec_roundtrip SOURCES codec_roundtrip_test.cc
  LIBS strider_can_protocol LABELS unit can)
