cmake_minimum_required(VERSION 3.20)
project(ascendo_mpi_consumer LANGUAGES CXX)
# An installed ascendo built with MPI: ascendo::mpi is exported and the package finds MPI.
find_package(ascendo REQUIRED)
if(NOT TARGET ascendo::mpi)
  message(FATAL_ERROR "the installed ascendo package has no ascendo::mpi")
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ascendo::mpi)
