# The PACS dock: its model (no widgets; tests drive it headless against Orthanc), the servers
# dialog and the panel.
add_library(fivrs_pacs_ui STATIC
  PacsSettings.cpp PacsSettings.h
  PacsModel.cpp PacsModel.h
  PacsServersDialog.cpp PacsServersDialog.h
  PacsPanel.cpp PacsPanel.h)
fivrs_module_headers(fivrs_pacs_ui app/pacs)
target_link_libraries(fivrs_pacs_ui PUBLIC Qt6::Widgets fivrs_io_pacs fivrs_io_store)
