# The document and its Qt models: what is loaded, the selection, the view state, and the table
# models the panels show. Qt Core/Gui (signals, item models); no widgets, no VTK.
add_library(fivrs_model STATIC
  Document.cpp Document.h
  SegmentTableModel.cpp SegmentTableModel.h
  DatasetTableModel.cpp DatasetTableModel.h)
fivrs_module_headers(fivrs_model model)
target_link_libraries(fivrs_model PUBLIC fivrs_core Qt6::Core Qt6::Gui)
