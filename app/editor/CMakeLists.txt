# The Segment editor dock: its model on the Document (no widgets; tests drive it headless) and the
# panel. The effects, masks and undo are editor/'s.
add_library(fivrs_editor_ui STATIC
  SegmentEditorModel.cpp SegmentEditorModel.h
  SegmentEditorPanel.cpp SegmentEditorPanel.h)
fivrs_module_headers(fivrs_editor_ui app/editor)
target_link_libraries(fivrs_editor_ui PUBLIC Qt6::Widgets fivrs_model fivrs_editor)
