// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digSetMacros.h
 * @brief vtkSetClampMacro for double properties that must not be NaN.
 *
 * vtkSetClampMacro stores a NaN as it is (every comparison with it is false), and a NaN
 * MemoryLimit then turned the memory guard off (no size is more than NaN). These setters clamp
 * as vtkSetClampMacro does and refuse a NaN with an error, keeping the value they had.
 */
#ifndef digSetMacros_h
#define digSetMacros_h

#include <vtkSetGet.h>

#include <cmath>

#define digSetClampNotNaNMacro(name, min, max)                                                     \
  virtual void Set##name(double _arg)                                                              \
  {                                                                                                \
    if (std::isnan(_arg))                                                                          \
    {                                                                                              \
      vtkErrorMacro(<< #name " cannot be NaN; it stays " << this->name << ".");                    \
      return;                                                                                      \
    }                                                                                              \
    const double clamped = _arg < (min) ? (min) : (_arg > (max) ? (max) : _arg);                   \
    if (this->name != clamped)                                                                     \
    {                                                                                              \
      this->name = clamped;                                                                        \
      this->Modified();                                                                            \
    }                                                                                              \
  }                                                                                                \
  virtual double Get##name##MinValue()                                                             \
  {                                                                                                \
    return (min);                                                                                  \
  }                                                                                                \
  virtual double Get##name##MaxValue()                                                             \
  {                                                                                                \
    return (max);                                                                                  \
  }

#endif
