# The session report (issue 20): its content from a recording and its metrics (ReportContent, no
# Qt), its PDF (ReportPdf, ReportPlot: Qt Gui's QPdfWriter and QPainter), the removed-volume
# pictures (RemovedVolumePictures: VTK offscreen) and the whole report in one call
# (SessionReport), for fivrs-cli report and the Metrics dock.
add_library(fivrs_report STATIC
  ReportContent.cpp ReportContent.h
  ReportPlot.cpp ReportPlot.h
  ReportPdf.cpp ReportPdf.h
  RemovedVolumePictures.cpp RemovedVolumePictures.h
  SessionReport.cpp SessionReport.h)
fivrs_module_headers(fivrs_report app/report)
target_link_libraries(fivrs_report PUBLIC fivrs_io_recording fivrs_io_replay fivrs_sim_metrics fivrs_vtk Qt6::Gui)
