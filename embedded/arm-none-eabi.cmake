# CMake toolchain file for Arm Cortex-M with the GNU Arm Embedded toolchain (arm-none-eabi-gcc).
#
#   cmake -S . -B build/cmake-arm -DCMAKE_TOOLCHAIN_FILE=embedded/arm-none-eabi.cmake \
#         -DCMAKE_BUILD_TYPE=MinSizeRel -DLUX_NO_FLOAT=ON [-DLUX_ARM_FLAGS="-mcpu=cortex-m4 ..."]
#
# LUX_ARM_FLAGS chooses the core (default: Cortex-M0+, the RP2040's, soft float). Only static
# libraries are test-linked: there is no C runtime or linker script here.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

set(LUX_ARM_FLAGS "-mcpu=cortex-m0plus -mthumb" CACHE STRING "Arm core flags for every compile")
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_C_FLAGS_INIT "${LUX_ARM_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${LUX_ARM_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${LUX_ARM_FLAGS}")
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
