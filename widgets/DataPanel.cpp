#include "DataPanel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "model/DatasetTableModel.h"
#include "model/Document.h"

namespace fivrs {

DataPanel::DataPanel(Document* document, QWidget* parent)
    : QWidget(parent), document_(document), model_(new DatasetTableModel(document, this)) {
  setObjectName("data-panel");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  table_ = new QTableView(this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->verticalHeader()->hide();
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  connect(table_, &QTableView::clicked, this, [this](const QModelIndex& i) { document_->setActiveIndex(i.row()); });
  layout->addWidget(table_, 1);

  auto* buttons = new QHBoxLayout;
  auto* open = new QPushButton(tr("Open..."), this);
  auto* close = new QPushButton(tr("Close"), this);
  close->setToolTip(tr("Close the selected data set"));
  connect(open, &QPushButton::clicked, this, &DataPanel::openRequested);
  connect(close, &QPushButton::clicked, this, [this] {
    const auto rows = table_->selectionModel()->selectedRows();
    document_->closeDataset(rows.isEmpty() ? document_->activeIndex() : rows.first().row());
  });
  buttons->addWidget(open);
  buttons->addWidget(close);
  buttons->addStretch(1);
  layout->addLayout(buttons);
}

}  // namespace fivrs
