# A project outside pamesh's tree that finds an installed pamesh the way
# README.md tells users to (tests/install/check_install.sh builds it).
cmake_minimum_required(VERSION 3.22)
project(pamesh_consumer LANGUAGES C)

find_package(pamesh REQUIRED CONFIG)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE pamesh::pamesh)
target_compile_options(consumer PRIVATE -Wall -Wextra -Werror -pedantic)
