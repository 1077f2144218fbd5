# PHANTOM_FUZZ=ON: the readers of every file and argument Phantom takes, and a libFuzzer target
# for each (tests/fuzz), instrumented with AddressSanitizer and UndefinedBehaviorSanitizer. No
# Vulkan, shaders, passes or programs: only what parses input. Configure a separate build
# directory with clang:
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DPHANTOM_FUZZ=ON
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PHANTOM_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()
if(PHANTOM_CORE_ONLY)
  message(FATAL_ERROR "PHANTOM_FUZZ and PHANTOM_CORE_ONLY exclude each other")
endif()

# Everything is instrumented for coverage and checked; the fuzz targets alone link libFuzzer's main.
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)

find_package(Threads REQUIRED)
find_package(glm REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d quality)
find_package(apriltag REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(embree 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_subdirectory(engine)
add_subdirectory(tests/fuzz)
