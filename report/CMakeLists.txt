# Report: metrics, run.json, pictures (OSMesa + FreeType + libpng), HTML.
file(GLOB _metrics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/metrics*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/difficulty*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/shortest_path*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/scenario_json*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/suite*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/run_json*.cpp)
file(GLOB _plot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plot/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/html*.cpp)
add_library(depbench_report_core STATIC ${_metrics_sources} ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/json_text.cpp)
target_include_directories(depbench_report_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(depbench_report_core PUBLIC depbench_sim nlohmann_json::nlohmann_json)

if(_plot_sources)
  add_library(depbench_plot STATIC ${_plot_sources})
  target_include_directories(depbench_plot PUBLIC ${PROJECT_SOURCE_DIR})
  # OSMesa is not linked: report/plot/gl_api.cpp dlopens it at the first picture, so a process
  # that draws nothing never maps libOSMesa and libLLVM behind it (docs/performance.md, peak
  # RSS). Only its headers are used here.
  target_include_directories(depbench_plot PRIVATE
                             $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_options(depbench_plot PRIVATE
                         $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_COMPILE_OPTIONS>)
  target_link_libraries(depbench_plot PUBLIC depbench_report_core PNG::PNG Freetype::Freetype
                        ${CMAKE_DL_LIBS})
  target_compile_definitions(depbench_plot PRIVATE DEPBENCH_FONT="${DEPBENCH_FONT}"
                             DEPBENCH_OSMESA_LIBRARY="${DEPBENCH_OSMESA_LIBRARY}")
endif()

add_library(depbench_report INTERFACE)
target_link_libraries(depbench_report INTERFACE depbench_report_core $<$<TARGET_EXISTS:depbench_plot>:depbench_plot>)
