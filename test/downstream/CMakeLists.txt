# SPDX-License-Identifier: GPL-3.0-or-later
# A user's project: finds the installed sovs package and links its imported target.
cmake_minimum_required(VERSION 3.16)
project(sovs_downstream LANGUAGES CXX)
find_package(sovs REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE sovs::sovs sovs::tag_pose sovs::robot_mujoco)
target_compile_definitions(downstream PRIVATE SOVS_DATA_DIR="${sovs_DATA_DIR}")
