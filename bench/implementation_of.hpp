// Builds an Implementation from a traversal written once, as a class with
//   static constexpr const char* name;
//   template <class T, class Sink> static Outcome trace(const Ray<T>&, Convention, cap, Sink&&);
//   template <class T> static void set_up(const Ray<T>&, Convention);
// so that timing and error measurement run the same code, only the sink differs.
#pragma once

#include <cstdint>
#include <vector>

#include "consume.hpp"
#include "implementations.hpp"

namespace celldda::bench {

template <class Traversal, class T>
Implementation<T> implementation_of() {
  return {
      Traversal::name,
      [](const std::vector<Ray<T>>& rays, Convention convention, std::uint64_t cap) {
        std::uint64_t entries = 0;
        for (const Ray<T>& ray : rays)
          entries += Traversal::trace(ray, convention, cap, [](const Entry<T>& e) { consume(e); }).entries;
        return entries;
      },
      [](const std::vector<Ray<T>>& rays, Convention convention) {
        for (const Ray<T>& ray : rays) Traversal::set_up(ray, convention);
        return static_cast<std::uint64_t>(rays.size());
      },
      [](const Ray<T>& ray, Convention convention, std::uint64_t cap) {
        Traced<T> traced;
        traced.outcome = Traversal::trace(ray, convention, cap,
                                          [&](const Entry<T>& e) { traced.entries.push_back(e); });
        return traced;
      },
  };
}

}  // namespace celldda::bench
