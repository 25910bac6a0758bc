// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class pqDIGResultsWidget
 * @brief Properties-panel widget of a group of read-only results (panel_widget="dig_results"):
 * one row per property, its value or "unknown" with the reason.
 *
 * The values come from vtkSMDIGSourceProxy, which keeps them those of the current execution
 * and -1 (the XML default) when they are not known; this widget only shows them. A -1 reads
 * "unknown", and a note under the rows says why: the filter has not run on the current settings
 * and input yet (until Apply or a view shows an output), or it ran and could not tell (see
 * Output Messages and the Topology table). Rows of properties with panel_visibility="advanced"
 * show with the panel's advanced properties. Each value is a read-only line edit named after its
 * property (".../ProxyPanel/dig_results/Genus" for the test player).
 */
#ifndef pqDIGResultsWidget_h
#define pqDIGResultsWidget_h

#include <pqPropertyWidget.h>

#include <QList>

class QLabel;
class QLineEdit;
class vtkSMProperty;
class vtkSMPropertyGroup;

class pqDIGResultsWidget : public pqPropertyWidget
{
  Q_OBJECT
  typedef pqPropertyWidget Superclass;

public:
  pqDIGResultsWidget(vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqDIGResultsWidget() override;

  void updateWidget(bool showingAdvancedProperties) override;

  /// What a result's line edit shows: the value, or "unknown" for -1.
  static QString displayText(int value);

private Q_SLOTS:
  void refresh();

private:
  Q_DISABLE_COPY(pqDIGResultsWidget)

  struct Row
  {
    vtkSMProperty* Property;
    QLabel* Label;
    QLineEdit* Value;
    bool Advanced;
  };
  QList<Row> Rows;
  QLabel* Note;
  bool ShowingAdvanced = false;
};

#endif
