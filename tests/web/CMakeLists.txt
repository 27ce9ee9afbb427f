# The monitor's browser tests: the page in headless Chromium (Debian's chromium) driven by
# playwright-core (service/web/node_modules), against a real `manobra serve`. They fail, not
# skip, when Chromium or the npm modules are missing. Screenshots go to out/web/.
find_program(MANOBRA_NODE node)
if(NOT MANOBRA_NODE)
  set(MANOBRA_NODE node)  # the tests then fail, saying so
endif()
foreach(case live scene path obstacles abort replay)
  add_test(NAME web.Monitor.${case}
           COMMAND ${MANOBRA_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/monitor_test.mjs ${case})
  set_tests_properties(web.Monitor.${case} PROPERTIES
    TIMEOUT 300
    RESOURCE_LOCK chromium
    ENVIRONMENT "MANOBRA_EXE=$<TARGET_FILE:manobra>;MANOBRA_SOURCE_DIR=${MANOBRA_SOURCE_DIR};OUT_DIR=${PROJECT_SOURCE_DIR}/out/web;XDG_CACHE_HOME=${MANOBRA_TEST_CACHE}")
endforeach()
