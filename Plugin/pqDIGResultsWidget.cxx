// SPDX-License-Identifier: BSD-3-Clause
#include "pqDIGResultsWidget.h"

#include "vtkSMDIGSourceProxy.h"

#include <pqCoreUtilities.h>
#include <pqProxyWidget.h>
#include <vtkCommand.h>
#include <vtkSMProperty.h>
#include <vtkSMPropertyGroup.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>

#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>

#include <cstring>

pqDIGResultsWidget::pqDIGResultsWidget(
  vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent)
  : Superclass(proxy, parent)
{
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  for (unsigned int i = 0; i < group->GetNumberOfProperties(); ++i)
  {
    vtkSMProperty* property = group->GetProperty(i);
    if (!property)
    {
      continue;
    }
    const char* name = proxy->GetPropertyName(property);
    const char* visibility = property->GetPanelVisibility();
    Row row;
    row.Property = property;
    row.Label = new QLabel(property->GetXMLLabel() ? property->GetXMLLabel() : name, this);
    row.Value = new QLineEdit(this);
    row.Value->setObjectName(name);
    row.Value->setReadOnly(true);
    row.Advanced = visibility && std::strcmp(visibility, "advanced") == 0;
    const QString help = pqProxyWidget::documentationText(property);
    row.Label->setToolTip(help);
    row.Value->setToolTip(help);
    const int r = layout->rowCount();
    layout->addWidget(row.Label, r, 0);
    layout->addWidget(row.Value, r, 1);
    this->Rows.push_back(row);
    pqCoreUtilities::connect(property, vtkCommand::ModifiedEvent, this, SLOT(refresh()));
  }
  this->Note = new QLabel(this);
  this->Note->setObjectName("Note");
  this->Note->setWordWrap(true);
  layout->addWidget(this->Note, layout->rowCount(), 0, 1, 2);
  layout->setColumnStretch(1, 1);
  pqCoreUtilities::connect(proxy, vtkSMDIGSourceProxy::ResultsChangedEvent, this, SLOT(refresh()));
  this->refresh();
}

pqDIGResultsWidget::~pqDIGResultsWidget() = default;

QString pqDIGResultsWidget::displayText(int value)
{
  return value == -1 ? QString("unknown") : QString::number(value);
}

void pqDIGResultsWidget::updateWidget(bool showingAdvancedProperties)
{
  this->ShowingAdvanced = showingAdvancedProperties;
  this->refresh();
}

void pqDIGResultsWidget::refresh()
{
  bool anyUnknown = false;
  for (const Row& row : this->Rows)
  {
    const int value = vtkSMPropertyHelper(row.Property).GetAsInt();
    row.Value->setText(displayText(value));
    const bool visible = !row.Advanced || this->ShowingAdvanced;
    row.Label->setVisible(visible);
    row.Value->setVisible(visible);
    anyUnknown = anyUnknown || (visible && value == -1);
  }
  auto* source = vtkSMDIGSourceProxy::SafeDownCast(this->proxy());
  QString note;
  if (source && !source->HasCurrentResults())
  {
    note = tr("Unknown until the filter runs on its current settings and input: Apply, or show "
              "one of its outputs.");
  }
  else if (anyUnknown)
  {
    note = tr("Unknown: the filter could not tell (see Output Messages and the Topology table).");
  }
  this->Note->setText(note);
  this->Note->setVisible(!note.isEmpty());
}
