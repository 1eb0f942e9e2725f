file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hmadem ${app_srcs})
target_link_libraries(hmadem PRIVATE hmadem_report hmadem_protocol hmadem_verification hmadem_study
                                     hmadem_design CLI11::CLI11)
