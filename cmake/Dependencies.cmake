# All dependencies are Debian packages (tools/install-deps). LCM 1.3.1 ships no CMake
# package files, so LCM and the other C/C++ libraries come through pkg-config; imported
# targets' include directories are SYSTEM, so their headers never trip our warnings.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
pkg_check_modules(OPENCV REQUIRED IMPORTED_TARGET opencv4)
pkg_check_modules(EIGEN3 REQUIRED IMPORTED_TARGET eigen3)
pkg_check_modules(YAMLCPP REQUIRED IMPORTED_TARGET yaml-cpp)

find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(Java REQUIRED COMPONENTS Development)

find_program(LCM_GEN lcm-gen REQUIRED)
set(LCM_JAR /usr/share/java/lcm.jar)
if(NOT EXISTS ${LCM_JAR})
  message(FATAL_ERROR "lcm.jar not found at ${LCM_JAR}: run tools/install-deps")
endif()
