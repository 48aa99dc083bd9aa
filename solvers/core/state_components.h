// State that the stages above the SPH core keep in SimulationState without the core knowing its
// type: the wake's elements and parameters (synthesis/wake_state.h), the surface tension stage's
// counters (surface/surface_tension_field.h), and whatever a new variant needs. One value per
// type, created on first use; copying the state copies every component (a deep copy, so that a
// copied state, e.g. a test's "before", does not share elements with the original).
//
// Lookups compare std::type_info over a short vector (a pointer comparison when the types match;
// libstdc++ may fall back to comparing names otherwise): stages look a component up once per
// call, never per particle. Each value lives on the heap, so a reference from get<T>() stays
// valid when other components are added.
#pragma once

#include <memory>
#include <type_traits>
#include <typeinfo>
#include <utility>
#include <vector>

namespace wake {

class StateComponents {
 public:
  StateComponents() = default;
  StateComponents(const StateComponents& other) { copyFrom(other); }
  StateComponents& operator=(const StateComponents& other) {
    if (this != &other) {
      StateComponents copy(other);  // if a clone throws, *this is left as it was
      items_.swap(copy.items_);
    }
    return *this;
  }
  StateComponents(StateComponents&&) noexcept = default;
  StateComponents& operator=(StateComponents&&) noexcept = default;
  ~StateComponents() = default;

  // The component of type T, or nullptr if none was created.
  template <class T>
  T* find() {
    static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "components are plain types");
    for (Item& item : items_)
      if (*item.type == typeid(T)) return &static_cast<Holder<T>&>(*item.value).value;
    return nullptr;
  }
  template <class T>
  const T* find() const {
    static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "components are plain types");
    for (const Item& item : items_)
      if (*item.type == typeid(T)) return &static_cast<const Holder<T>&>(*item.value).value;
    return nullptr;
  }

  // The component of type T, value-initialised on first use.
  template <class T>
  T& get() {
    if (T* found = find<T>()) return *found;
    items_.push_back({&typeid(T), std::make_unique<Holder<T>>()});
    return static_cast<Holder<T>&>(*items_.back().value).value;
  }

  // Copies every component of `other` into this one, replacing those of the same type.
  void assignFrom(const StateComponents& other) {
    for (const Item& item : other.items_) {
      bool replaced = false;
      for (Item& mine : items_)
        if (*mine.type == *item.type) mine.value = item.value->clone(), replaced = true;
      if (!replaced) items_.push_back({item.type, item.value->clone()});
    }
  }

 private:
  struct Base {
    virtual ~Base() = default;
    virtual std::unique_ptr<Base> clone() const = 0;
  };
  template <class T>
  struct Holder final : Base {
    T value{};
    std::unique_ptr<Base> clone() const override { return std::make_unique<Holder>(*this); }
  };
  struct Item {
    const std::type_info* type;
    std::unique_ptr<Base> value;
  };

  void copyFrom(const StateComponents& other) {
    for (const Item& item : other.items_) items_.push_back({item.type, item.value->clone()});
  }

  std::vector<Item> items_;
};

}  // namespace wake
