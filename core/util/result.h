#pragma once

#include <string>
#include <utility>
#include <variant>

namespace yalta {

// The outcome of a fallible call that crosses a library boundary: a value, or an error
// message meant for a person. No exception leaves the core (DESIGN.md §3).
template<class T>
class Result {
public:
    static Result success(T value) { return Result(std::in_place_index<0>, std::move(value)); }
    static Result failure(std::string message) {
        return Result(std::in_place_index<1>, std::move(message));
    }

    bool ok() const { return m_data.index() == 0; }
    explicit operator bool() const { return ok(); }
    const T &value() const & { return std::get<0>(m_data); }
    T &value() & { return std::get<0>(m_data); }
    T &&value() && { return std::get<0>(std::move(m_data)); }
    const std::string &error() const { return std::get<1>(m_data); }

private:
    template<std::size_t I, class U>
    Result(std::in_place_index_t<I> index, U &&payload)
        : m_data(index, std::forward<U>(payload)) {}

    std::variant<T, std::string> m_data;
};

// For calls that succeed with nothing to return.
struct Done {};
using Status = Result<Done>;
inline Status succeeded() {
    return Status::success(Done{});
}

} // namespace yalta
