# fivrs-cli: the commands are a library (the tests call them in-process, compiled once), the
# executable only parses the command line and dispatches.
add_library(fivrs_cli_commands STATIC
  CliFail.h
  RenderCommand.cpp RenderCommand.h
  DrillCommand.cpp DrillCommand.h
  ReplayCommand.cpp ReplayCommand.h
  MetricsCommand.cpp MetricsCommand.h
  PacsCommand.cpp PacsCommand.h
  EditCommand.cpp EditCommand.h)
fivrs_module_headers(fivrs_cli_commands app/cli)
target_link_libraries(fivrs_cli_commands PUBLIC fivrs_editor fivrs_engine fivrs_io fivrs_sim fivrs_sim_metrics fivrs_io_replay fivrs_io_pacs fivrs_vtk
  PRIVATE nlohmann_json::nlohmann_json)

add_executable(fivrs-cli main.cpp)
target_link_libraries(fivrs-cli PRIVATE fivrs_cli_commands nlohmann_json::nlohmann_json)
