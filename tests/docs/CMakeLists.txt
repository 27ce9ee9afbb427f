# Every example marked `<!-- example… -->` in README.md and docs/*.md runs as written
# (tests/docs/examples_test.sh says how examples are marked). At least 8 are marked.
add_test(NAME docs.examples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples_test.sh $<TARGET_FILE:manobra>
          ${MANOBRA_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/examples_work 8)
set_tests_properties(docs.examples PROPERTIES TIMEOUT 600
  ENVIRONMENT "XDG_CACHE_HOME=${MANOBRA_TEST_CACHE}")
