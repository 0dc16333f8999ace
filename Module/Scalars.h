// Scalar types of a volume and the map from scalar values to classification-table entries.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

namespace slicecast
{

/// The scalar types a volume may hold: every VTK scalar type from char to double.
enum class ScalarType
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Int64,
  UInt64,
  Float32,
  Float64
};

const char* ScalarTypeName(ScalarType type);
bool IsFloatingPoint(ScalarType type);

/// Calls `f(T{})` with a value of the C++ type that `type` names, so that one generic lambda
/// serves every scalar type.
template <class F>
decltype(auto) DispatchScalarType(ScalarType type, F&& f)
{
  switch (type)
  {
    case ScalarType::Int8: return f(std::int8_t{});
    case ScalarType::UInt8: return f(std::uint8_t{});
    case ScalarType::Int16: return f(std::int16_t{});
    case ScalarType::UInt16: return f(std::uint16_t{});
    case ScalarType::Int32: return f(std::int32_t{});
    case ScalarType::UInt32: return f(std::uint32_t{});
    case ScalarType::Int64: return f(std::int64_t{});
    case ScalarType::UInt64: return f(std::uint64_t{});
    case ScalarType::Float32: return f(float{});
    case ScalarType::Float64: break;
  }
  return f(double{});
}

/// Maps a scalar value onto an entry of the classification tables.
///
/// The tables follow vtkFixedPointVolumeRayCastMapper so that both mappers classify alike:
/// integer data whose range spans at most 32768 values gets one entry per integer value;
/// everything else (floating point, wide integer ranges) gets 32768 entries spread evenly
/// over the data range. Entry i stands for the scalar `minimum + i / scale`. Unlike the
/// fixed-point mapper, which truncates, a sample takes the nearest entry.
struct ScalarMapping
{
  static constexpr int MaximumTableSize = 32768;

  double Minimum = 0.0;
  double Maximum = 0.0;
  double Scale = 1.0;
  int TableSize = 1;

  static ScalarMapping ForRange(ScalarType type, double minimum, double maximum);

  /// The entry of `value`, clamped to the table. NaN maps to entry 0; callers that must
  /// treat NaN as transparent test for it first.
  int IndexOf(double value) const
  {
    const double x = std::floor((value - this->Minimum) * this->Scale + 0.5);
    if (!(x > 0.0))
    {
      return 0;
    }
    return x >= this->TableSize - 1 ? this->TableSize - 1 : static_cast<int>(x);
  }
};

} // namespace slicecast
