# tools/check-deps: it passes on a real trace of what it must allow, and names
# the file and the package when install-deps lacks one (the -lstdc++_nano
# archive of libstdc++-arm-none-eabi-newlib, the case that once broke CI on a
# new machine), a program from no Debian package, and an unpinned venv package.
add_test(NAME check_deps_catches_a_missing_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_deps_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(check_deps_catches_a_missing_package PROPERTIES TIMEOUT 120)
