// PointDetail editor: the controls the tool panels are made of, named (tests find them by name)
// and explained (a tool tip each).
#pragma once

#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSpinBox>
#include <QToolButton>

namespace pointdetail::editor
{

/// A button that stays pressed while its tool takes the mouse.
inline QToolButton* ToolControl(
  QWidget* parent, const char* name, const char* text, const char* tip)
{
  auto* button = new QToolButton(parent);
  button->setObjectName(name);
  button->setText(text);
  button->setCheckable(true);
  button->setToolTip(tip);
  return button;
}

inline QDoubleSpinBox* NumberControl(QWidget* parent, const char* name, double low, double high,
  double value, int decimals, const char* tip)
{
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setDecimals(decimals);
  box->setRange(low, high);
  box->setValue(value);
  box->setToolTip(tip);
  return box;
}

inline QSpinBox* CountControl(
  QWidget* parent, const char* name, int low, int high, int value, const char* tip)
{
  auto* box = new QSpinBox(parent);
  box->setObjectName(name);
  box->setRange(low, high);
  box->setValue(value);
  box->setToolTip(tip);
  return box;
}

inline QPushButton* ButtonControl(
  QWidget* parent, const char* name, const char* text, const char* tip = nullptr)
{
  auto* button = new QPushButton(text, parent);
  button->setObjectName(name);
  if (tip)
  {
    button->setToolTip(tip);
  }
  return button;
}

} // namespace pointdetail::editor
