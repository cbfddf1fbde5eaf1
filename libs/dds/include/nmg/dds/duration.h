#pragma once
#include <cstdint>

#include <fastrtps/rtps/common/Time_t.h>

namespace nmg::dds {

// Integer nanoseconds to the DDS duration type.
inline eprosima::fastrtps::Duration_t duration_of(std::int64_t ns) {
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(ns / 1'000'000'000),
                                        static_cast<uint32_t>(ns % 1'000'000'000));
}

}  // namespace nmg::dds
