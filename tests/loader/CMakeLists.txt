# glTF loader unit tests on tests/data (tools/dev/scenegen/generate_test_data.py) and render
# tests of the Box-like assets by pixel probes; the compressed corpus (tests/data/compressed)
# rendered against its uncompressed sources.
obscura_add_gtest(loader_tests
  loader_test.cpp
  loader_render_test.cpp
  compressed_corpus_test.cpp
  decoded_geometry_test.cpp
  data_uri_test.cpp)
add_dependencies(loader_tests obscura-render)
