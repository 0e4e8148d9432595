# A program that only tracks: the `tracking` component, nothing that draws.
cmake_minimum_required(VERSION 3.25)
project(ThirdEyeTrackingConsumer LANGUAGES CXX)
find_package(ThirdEye 0.1 REQUIRED COMPONENTS tracking)
add_executable(tracking-consumer main.cpp)
target_link_libraries(tracking-consumer PRIVATE thirdeye::tracking)
