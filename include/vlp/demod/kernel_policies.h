// What each kernel policy of the banks must provide, as C++17 detection
// traits: the banks static_assert them, so a kernel that lacks a function,
// takes other arguments or returns another type fails to build with the
// policy's name in the message, not deep inside a bank's template.
//
//   mix kernel (BasicIqDemodulatorBank, mix_kernel.h)
//     template <uint32_t kFrames> using Reference = a table type with
//         Set(u, cos_q15, sin_q15) (the bank fills it once);
//     DotPair Mix(x, reference, position, n);
//     void MixEmitters(x, references, emitters, position, n, partial, stride);
//   resonate-rotate kernel (BasicGoertzelBank, resonate_rotate_kernel.h)
//     void Run(input, len, coefficient, s1, s2, lanes);
//     static constexpr bool RunsRows(int shift);   (a constant expression)
//     void RunRows(channel0, stride, shift, len, coefficient, s1, s2, lanes);
//     void AddRuns(last, word, step, s1, s2, sums, count);
//   front end (both banks' statistics, split and taper, front_end.h)
//     uint32_t Accumulate(frames, n, clip_low, clip_high, stats);
//     uint32_t SplitAndAccumulate(frames, n, channel0, stride, clip_low, clip_high, stats);
//     void TaperRows(channel0, stride, weights, n);
#pragma once

#include <stddef.h>
#include <stdint.h>

#include <type_traits>
#include <utility>

#include "vlp/demod/mix_kernel.h"
#include "vlp/demod/window_result.h"
#include "vlp/nco/nco.h"
#include "vlp/ring/adc_frame.h"

namespace vlp::demod {
namespace policy_detail {

template <class K, uint32_t kFrames>
using MixReference = typename K::template Reference<kFrames>;

template <class K, uint32_t kFrames, class = void>
struct HasReference : std::false_type {};
template <class K, uint32_t kFrames>
struct HasReference<K, kFrames,
                    std::void_t<decltype(std::declval<MixReference<K, kFrames>&>().Set(uint32_t{}, int16_t{},
                                                                                        int16_t{}))>>
    : std::true_type {};

template <class K, uint32_t kFrames, class = void>
struct HasMix : std::false_type {};
template <class K, uint32_t kFrames>
struct HasMix<K, kFrames,
              std::void_t<decltype(K::Mix(std::declval<const int16_t*>(),
                                          std::declval<const MixReference<K, kFrames>&>(), uint32_t{}, size_t{}))>>
    : std::is_same<decltype(K::Mix(std::declval<const int16_t*>(), std::declval<const MixReference<K, kFrames>&>(),
                                   uint32_t{}, size_t{})),
                   DotPair> {};

template <class K, uint32_t kFrames, class = void>
struct HasMixEmitters : std::false_type {};
template <class K, uint32_t kFrames>
struct HasMixEmitters<K, kFrames,
                      std::void_t<decltype(K::MixEmitters(std::declval<const int16_t*>(),
                                                          std::declval<const MixReference<K, kFrames>*>(), size_t{},
                                                          uint32_t{}, size_t{}, std::declval<DotPair*>(), size_t{}))>>
    : std::true_type {};

template <class K, class = void>
struct HasRun : std::false_type {};
template <class K>
struct HasRun<K, std::void_t<decltype(K::Run(std::declval<const int32_t (*)[kChannels]>(), uint32_t{},
                                             std::declval<const int32_t*>(), std::declval<int32_t*>(),
                                             std::declval<int32_t*>(), size_t{}))>> : std::true_type {};

// RunsRows(shift) must be usable as a template argument: a constant.
template <class K, class = void>
struct HasConstantRunsRows : std::false_type {};
template <class K>
struct HasConstantRunsRows<K, std::void_t<std::bool_constant<K::RunsRows(5)>>>
    : std::is_same<decltype(K::RunsRows(5)), bool> {};

template <class K, class = void>
struct HasRunRows : std::false_type {};
template <class K>
struct HasRunRows<K, std::void_t<decltype(K::RunRows(std::declval<const int16_t*>(), size_t{}, int{}, uint32_t{},
                                                     std::declval<const int32_t*>(), std::declval<int32_t*>(),
                                                     std::declval<int32_t*>(), size_t{}))>> : std::true_type {};

template <class K, class = void>
struct HasAddRuns : std::false_type {};
template <class K>
struct HasAddRuns<K, std::void_t<decltype(K::AddRuns(uint32_t{}, std::declval<const uint32_t*>(),
                                                     std::declval<const nco::CosSin*>(), std::declval<int32_t*>(),
                                                     std::declval<int32_t*>(),
                                                     std::declval<ChannelIq (*)[kChannels]>(), size_t{}))>>
    : std::true_type {};

template <class K, class = void>
struct HasAccumulate : std::false_type {};
template <class K>
struct HasAccumulate<K, std::void_t<decltype(K::Accumulate(std::declval<const AdcFrame*>(), size_t{}, int16_t{},
                                                           int16_t{}, std::declval<ChannelStats*>()))>>
    : std::is_same<decltype(K::Accumulate(std::declval<const AdcFrame*>(), size_t{}, int16_t{}, int16_t{},
                                          std::declval<ChannelStats*>())),
                   uint32_t> {};

template <class K, class = void>
struct HasSplitAndAccumulate : std::false_type {};
template <class K>
struct HasSplitAndAccumulate<
    K, std::void_t<decltype(K::SplitAndAccumulate(std::declval<const AdcFrame*>(), size_t{},
                                                  std::declval<int16_t*>(), size_t{}, int16_t{}, int16_t{},
                                                  std::declval<ChannelStats*>()))>>
    : std::is_same<decltype(K::SplitAndAccumulate(std::declval<const AdcFrame*>(), size_t{},
                                                  std::declval<int16_t*>(), size_t{}, int16_t{}, int16_t{},
                                                  std::declval<ChannelStats*>())),
                   uint32_t> {};

template <class K, class = void>
struct HasTaperRows : std::false_type {};
template <class K>
struct HasTaperRows<K, std::void_t<decltype(K::TaperRows(std::declval<int16_t*>(), size_t{},
                                                         std::declval<const int32_t*>(), size_t{}))>>
    : std::true_type {};

}  // namespace policy_detail

// Each check names what is missing; the banks call these with their chunk.
template <class K, uint32_t kFrames>
constexpr bool CheckMixKernel() {
  using namespace policy_detail;
  static_assert(HasReference<K, kFrames>::value,
                "mix kernel: needs template <uint32_t> using Reference, a table with Set(u, cos, sin)");
  static_assert(HasMix<K, kFrames>::value, "mix kernel: needs static DotPair Mix(x, reference, position, n)");
  static_assert(HasMixEmitters<K, kFrames>::value,
                "mix kernel: needs static void MixEmitters(x, references, emitters, position, n, partial, stride)");
  return true;
}

template <class K>
constexpr bool CheckResonateRotateKernel() {
  using namespace policy_detail;
  static_assert(HasRun<K>::value, "resonate-rotate kernel: needs static void Run(input, len, coefficient, s1, s2, lanes)");
  static_assert(HasConstantRunsRows<K>::value, "resonate-rotate kernel: needs static constexpr bool RunsRows(int shift)");
  static_assert(HasRunRows<K>::value,
                "resonate-rotate kernel: needs static void RunRows(channel0, stride, shift, len, coefficient, s1, s2, "
                "lanes)");
  static_assert(HasAddRuns<K>::value,
                "resonate-rotate kernel: needs static void AddRuns(last, word, step, s1, s2, sums, count)");
  return true;
}

template <class K>
constexpr bool CheckFrontEnd() {
  using namespace policy_detail;
  static_assert(HasAccumulate<K>::value,
                "front end: needs static uint32_t Accumulate(frames, n, clip_low, clip_high, stats)");
  static_assert(HasSplitAndAccumulate<K>::value,
                "front end: needs static uint32_t SplitAndAccumulate(frames, n, channel0, stride, clip_low, "
                "clip_high, stats)");
  static_assert(HasTaperRows<K>::value, "front end: needs static void TaperRows(channel0, stride, weights, n)");
  return true;
}

}  // namespace vlp::demod
