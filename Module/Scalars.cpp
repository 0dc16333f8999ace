#include "Scalars.h"

namespace slicecast
{

const char* ScalarTypeName(ScalarType type)
{
  switch (type)
  {
    case ScalarType::Int8: return "int8";
    case ScalarType::UInt8: return "uint8";
    case ScalarType::Int16: return "int16";
    case ScalarType::UInt16: return "uint16";
    case ScalarType::Int32: return "int32";
    case ScalarType::UInt32: return "uint32";
    case ScalarType::Int64: return "int64";
    case ScalarType::UInt64: return "uint64";
    case ScalarType::Float32: return "float32";
    case ScalarType::Float64: return "float64";
  }
  return "unknown";
}

bool IsFloatingPoint(ScalarType type)
{
  return type == ScalarType::Float32 || type == ScalarType::Float64;
}

ScalarMapping ScalarMapping::ForRange(ScalarType type, double minimum, double maximum)
{
  ScalarMapping m;
  if (!(maximum >= minimum)) // empty or NaN range: one entry
  {
    minimum = maximum = 0.0;
  }
  m.Minimum = minimum;
  m.Maximum = maximum;
  const double range = maximum - minimum;
  if (!IsFloatingPoint(type) && range < MaximumTableSize)
  {
    m.TableSize = static_cast<int>(range) + 1;
    m.Scale = 1.0;
  }
  else
  {
    m.TableSize = MaximumTableSize;
    m.Scale = range > 0.0 ? (MaximumTableSize - 1) / range : 1.0;
  }
  return m;
}

} // namespace slicecast
