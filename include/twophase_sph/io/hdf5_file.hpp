/// \file hdf5_file.hpp
/// \brief Small RAII wrapper over the HDF5 C API (host only): 1-D and 2-D datasets of a few
///        element types and scalar attributes on the file root. Every HDF5 failure becomes a
///        std::runtime_error naming the file, the object and the operation.
///
/// Needs HDF5 on the include path (link the CMake target `twophase_sph_hdf5`). Without it this
/// header declares nothing, so that a build without HDF5 can still compile every header.
/// HDF5's automatic error printing is switched off only for the duration of each call (the
/// previous handler is saved and restored), so no global setting changes are visible. Like the
/// HDF5 library itself (serial build), one hdf5_file must not be used from several threads.
#pragma once

#if __has_include(<hdf5.h>)
#include <hdf5.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace twophase_sph::io {

/// \brief Element types of datasets (stored little-endian IEEE / two's complement in the file).
enum class scalar_type { float32, float64, uint8, uint32, int32, uint64, int64, other };

/// \brief Element type and shape (row-major, slowest dimension first) of a dataset.
struct dataset_info {
  scalar_type type = scalar_type::other;
  std::vector<std::uint64_t> shape;
};

namespace detail {

/// \brief Position of T in scalar_type order, -1 for an unsupported type.
template <class T>
inline constexpr int scalar_index = std::is_same_v<T, float>           ? 0
                                    : std::is_same_v<T, double>        ? 1
                                    : std::is_same_v<T, std::uint8_t>  ? 2
                                    : std::is_same_v<T, std::uint32_t> ? 3
                                    : std::is_same_v<T, std::int32_t>  ? 4
                                    : std::is_same_v<T, std::uint64_t> ? 5
                                    : std::is_same_v<T, std::int64_t>  ? 6
                                                                       : -1;

/// \brief The element types hdf5_file reads and writes.
template <class T>
concept hdf5_scalar = scalar_index<T>
>= 0;

/// \brief scalar_type of a C++ element type.
template <hdf5_scalar T>
constexpr scalar_type scalar_type_of() {
  return static_cast<scalar_type>(scalar_index<T>);
}

/// \brief HDF5 type of `s`: native (in memory) or portable little-endian (in the file).
inline hid_t h5_type(scalar_type s, bool in_file) {
  const hid_t native[] = {H5T_NATIVE_FLOAT, H5T_NATIVE_DOUBLE, H5T_NATIVE_UINT8, H5T_NATIVE_UINT32,
                          H5T_NATIVE_INT32, H5T_NATIVE_UINT64, H5T_NATIVE_INT64};
  const hid_t file[] = {H5T_IEEE_F32LE, H5T_IEEE_F64LE, H5T_STD_U8LE, H5T_STD_U32LE,
                        H5T_STD_I32LE,  H5T_STD_U64LE,  H5T_STD_I64LE};
  return (in_file ? file : native)[static_cast<int>(s)];
}

/// \brief Name of a scalar_type ("float32", ...).
inline const char* to_string(scalar_type s) {
  constexpr const char* names[] = {"float32", "float64", "uint8", "uint32", "int32", "uint64", "int64", "other"};
  return names[static_cast<int>(s)];
}

/// \brief Silences HDF5's automatic error printing for its lifetime; restores the previous handler.
class error_silencer {
 public:
  error_silencer() noexcept : saved_(H5Eget_auto2(H5E_DEFAULT, &func_, &data_) >= 0) {
    if (saved_) H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~error_silencer() {
    if (saved_) H5Eset_auto2(H5E_DEFAULT, func_, data_);
  }
  error_silencer(error_silencer&&) = delete;  // no copies, no moves

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
  bool saved_;
};

/// \brief The innermost (most specific) message of HDF5's current error stack; clears the stack.
inline std::string error_details() {
  std::string out;
  auto walk = [](unsigned n, const H5E_error2_t* e, void* client) -> herr_t {
    if (n == 0 && e != nullptr && e->desc != nullptr) *static_cast<std::string*>(client) = e->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, walk, &out);
  H5Eclear2(H5E_DEFAULT);
  for (char& c : out) c = c == '\n' ? ' ' : c;
  return out.empty() ? std::string("no HDF5 error details") : out;
}

/// \brief Owns one HDF5 identifier and closes it with the matching H5?close function.
class handle {
 public:
  handle(hid_t id, herr_t (*close)(hid_t)) noexcept : id_(id), close_(close) {}
  handle(handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  handle& operator=(handle&&) = delete;
  ~handle() {
    if (id_ >= 0) close_(id_);
  }
  [[nodiscard]] hid_t get() const noexcept { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

}  // namespace detail

/// \brief An open HDF5 file: created (truncating) for writing, or opened read-only. Move-only.
class hdf5_file {
 public:
  /// \brief truncate: create or empty the file for writing; read_only: open an existing file.
  enum class mode { truncate, read_only };

  /// \brief Creates (truncating) or opens read-only the file at `path`; throws std::runtime_error.
  hdf5_file(std::filesystem::path path, mode m) : path_(std::move(path)) {
    detail::error_silencer quiet;
    if (m == mode::read_only) {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(path_, ec)) fail("open", "", "the file does not exist");
#if H5_VERSION_GE(1, 12, 0)
      const htri_t is_h5 = H5Fis_accessible(path_.c_str(), H5P_DEFAULT);
#else
      const htri_t is_h5 = H5Fis_hdf5(path_.c_str());
#endif
      if (is_h5 <= 0) fail("open", "", is_h5 == 0 ? "not an HDF5 file" : "");
    }
    const detail::handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);  // H5Fclose closes everything
    if (fapl.get() < 0 || H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) < 0) fail("set up access of", "");
    id_ = m == mode::truncate ? H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get())
                              : H5Fopen(path_.c_str(), H5F_ACC_RDONLY, fapl.get());
    if (id_ < 0) fail(m == mode::truncate ? "create" : "open", "");
  }
  hdf5_file(hdf5_file&& o) noexcept : path_(std::move(o.path_)), id_(std::exchange(o.id_, H5I_INVALID_HID)) {}
  hdf5_file& operator=(hdf5_file&&) = delete;
  /// \brief Closes the file if still open, ignoring errors (call close() to see them).
  ~hdf5_file() {
    detail::error_silencer quiet;
    if (id_ >= 0) H5Fclose(id_);
  }

  /// \brief Flushes and closes the file; throws if HDF5 reports an error. Idempotent.
  void close() {
    detail::error_silencer quiet;
    if (id_ >= 0 && H5Fclose(std::exchange(id_, H5I_INVALID_HID)) < 0) fail("close", "");
  }

  /// \brief The file's path as given to the constructor.
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return path_; }

  /// \brief Writes a new 1-D dataset (intermediate groups of `name` are created).
  template <detail::hdf5_scalar T>
  void write(std::string_view name, std::span<const T> data) {
    const hsize_t dims[1] = {data.size()};
    write_nd(name, data.data(), dims, 1);
  }

  /// \brief Writes a new 2-D dataset of rows × cols values, row-major (e.g. N × 3 vectors).
  template <detail::hdf5_scalar T>
  void write_matrix(std::string_view name, const T* data, std::size_t rows, std::size_t cols) {
    const hsize_t dims[2] = {rows, cols};
    write_nd(name, data, dims, 2);
  }

  /// \brief Reads a whole dataset of any rank, flattened row-major. The stored element type must
  ///        be T exactly (no silent conversion); see info() to dispatch on the stored type.
  template <detail::hdf5_scalar T>
  [[nodiscard]] std::vector<T> read(std::string_view name) const {
    detail::error_silencer quiet;
    constexpr scalar_type want = detail::scalar_type_of<T>();
    const dataset_info di = info(name);
    if (di.type != want)
      fail("read", name,
           std::string("stored type is ") + detail::to_string(di.type) + ", requested " + detail::to_string(want));
    std::size_t n = 1;
    for (std::uint64_t d : di.shape) n *= static_cast<std::size_t>(d);
    std::vector<T> out(n);
    if (n == 0) return out;
    const detail::handle ds(H5Dopen2(id_, std::string(name).c_str(), H5P_DEFAULT), H5Dclose);
    if (ds.get() < 0 || H5Dread(ds.get(), detail::h5_type(want, false), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0)
      fail("read", name);
    return out;
  }

  /// \brief Element type and shape of a dataset; throws if there is no such dataset.
  [[nodiscard]] dataset_info info(std::string_view name) const {
    detail::error_silencer quiet;
    const std::string n(name);
    const detail::handle ds(H5Dopen2(id_, n.c_str(), H5P_DEFAULT), H5Dclose);
    if (ds.get() < 0) fail("open dataset", n);
    const detail::handle t(H5Dget_type(ds.get()), H5Tclose), sp(H5Dget_space(ds.get()), H5Sclose);
    const int rank = sp.get() < 0 ? -1 : H5Sget_simple_extent_ndims(sp.get());
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank < 0 ? 0 : rank));
    if (t.get() < 0 || rank < 0 || H5Sget_simple_extent_dims(sp.get(), dims.data(), nullptr) < 0)
      fail("query dataset", n);
    dataset_info di{scalar_type::other, std::vector<std::uint64_t>(dims.begin(), dims.end())};
    const H5T_class_t c = H5Tget_class(t.get());
    for (int i = 0; i < static_cast<int>(scalar_type::other); ++i) {  // class, size and signedness match
      const hid_t f = detail::h5_type(static_cast<scalar_type>(i), true);
      if (H5Tget_class(f) == c && H5Tget_size(f) == H5Tget_size(t.get()) &&
          (c != H5T_INTEGER || H5Tget_sign(f) == H5Tget_sign(t.get())))
        di.type = static_cast<scalar_type>(i);
    }
    return di;
  }

  /// \brief Whether `path` (e.g. "a/b") names an existing object (dataset or group).
  [[nodiscard]] bool exists(std::string_view path) const {
    detail::error_silencer quiet;
    if (path.empty() || path == "/") return !path.empty();
    for (std::size_t pos = 0; pos != std::string_view::npos;) {  // every prefix must exist
      pos = path.find('/', pos + 1);
      const std::string prefix(path.substr(0, pos));
      const htri_t e = H5Lexists(id_, prefix.c_str(), H5P_DEFAULT);
      if (e < 0) fail("look up", prefix);
      if (e == 0) return false;
    }
    return true;
  }

  /// \brief Names of the datasets directly inside `group` (sorted by name; groups are skipped).
  [[nodiscard]] std::vector<std::string> list_datasets(std::string_view group = "/") const {
    detail::error_silencer quiet;
    const std::string g(group);
    const detail::handle gid(H5Gopen2(id_, g.c_str(), H5P_DEFAULT), H5Gclose);
    H5G_info_t gi{};
    if (gid.get() < 0 || H5Gget_info(gid.get(), &gi) < 0) fail("list", g);
    std::vector<std::string> out;
    for (hsize_t i = 0; i < gi.nlinks; ++i) {
      auto name_of = [&](char* buf, std::size_t size) {
        return H5Lget_name_by_idx(gid.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, buf, size, H5P_DEFAULT);
      };
      const ssize_t len = name_of(nullptr, 0);
      std::string name(static_cast<std::size_t>(len < 0 ? 0 : len) + 1, '\0');
      if (len < 0 || name_of(name.data(), name.size()) < 0) fail("list", g);
      name.resize(static_cast<std::size_t>(len));
      const detail::handle obj(H5Oopen(gid.get(), name.c_str(), H5P_DEFAULT), H5Oclose);
      if (obj.get() < 0) fail("open", g + "/" + name);
      if (H5Iget_type(obj.get()) == H5I_DATASET) out.push_back(std::move(name));
    }
    return out;
  }

  /// \brief Sets (or replaces) a double attribute on the file root.
  void set_attribute(std::string_view name, double v) { set_attr(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v); }
  /// \brief Sets (or replaces) a 64-bit integer attribute on the file root.
  void set_attribute(std::string_view name, std::int64_t v) { set_attr(name, H5T_STD_I64LE, H5T_NATIVE_INT64, &v); }
  /// \brief Any other integer type is stored as int64 (so that `set_attribute("n", 3)` works).
  template <std::integral I>
  requires(!std::is_same_v<I, bool> && !std::is_same_v<I, std::int64_t>) void set_attribute(std::string_view name,
                                                                                            I v) {
    set_attribute(name, static_cast<std::int64_t>(v));
  }
  /// \brief Sets (or replaces) a variable-length UTF-8 string attribute on the file root.
  void set_attribute(std::string_view name, std::string_view v) { set_string_attr(name, v, "."); }
  /// \brief Sets (or replaces) a variable-length UTF-8 string attribute on the dataset `dataset`
  ///        (e.g. its `units`).
  void set_dataset_attribute(std::string_view dataset, std::string_view name, std::string_view v) {
    if (!exists(dataset)) fail("set an attribute of", dataset, "no such dataset");
    set_string_attr(name, v, dataset);
  }
  /// \brief Sets a string attribute (a string literal would otherwise pick no overload).
  void set_attribute(std::string_view name, const char* v) { set_attribute(name, std::string_view(v)); }

  /// \brief Whether the file root has an attribute `name`.
  [[nodiscard]] bool has_attribute(std::string_view name) const {
    detail::error_silencer quiet;
    const htri_t e = H5Aexists(id_, std::string(name).c_str());
    if (e < 0) fail("look up attribute", name);
    return e > 0;
  }
  /// \brief Reads a floating-point root attribute.
  [[nodiscard]] double get_attribute_double(std::string_view name) const { return get_attr<double>(name, H5T_FLOAT); }
  /// \brief Reads an integer root attribute as int64.
  [[nodiscard]] std::int64_t get_attribute_int64(std::string_view name) const {
    return get_attr<std::int64_t>(name, H5T_INTEGER);
  }
  /// \brief Reads a string root attribute (variable- or fixed-length).
  [[nodiscard]] std::string get_attribute_string(std::string_view name) const { return get_string_attr(name, "."); }
  /// \brief Reads a string attribute of the dataset `dataset` (e.g. its `units`).
  [[nodiscard]] std::string get_dataset_attribute(std::string_view dataset, std::string_view name) const {
    if (!exists(dataset)) fail("read an attribute of", dataset, "no such dataset");
    return get_string_attr(name, dataset);
  }

 private:
  [[nodiscard]] std::string get_string_attr(std::string_view name, std::string_view object) const {
    detail::error_silencer quiet;
    const auto [a, ft] = open_attr(name, H5T_STRING, object);
    const htri_t vl = H5Tis_variable_str(ft.get());
    const detail::handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    if (vl < 0 || mt.get() < 0 || H5Tset_cset(mt.get(), H5Tget_cset(ft.get())) < 0) fail("read attribute", name);
    if (vl > 0) {
      char* p = nullptr;
      if (H5Tset_size(mt.get(), H5T_VARIABLE) < 0 || H5Aread(a.get(), mt.get(), &p) < 0) fail("read attribute", name);
      std::string s = p ? p : "";
      H5free_memory(p);
      return s;
    }
    std::string s(H5Tget_size(ft.get()) + 1, '\0');  // fixed length: NUL-terminated or NUL-padded
    if (H5Tset_size(mt.get(), s.size()) < 0 || H5Aread(a.get(), mt.get(), s.data()) < 0) fail("read attribute", name);
    s.resize(s.find('\0'));
    return s;
  }
  [[noreturn]] void fail(std::string_view op, std::string_view object, std::string details = {}) const {
    if (details.empty()) details = detail::error_details();
    std::string msg = "twophase_sph::io::hdf5_file: cannot " + std::string(op);
    if (!object.empty()) msg += " '" + std::string(object) + "' in";
    throw std::runtime_error(msg + " '" + path_.string() + "': " + details);
  }

  template <class T>
  void write_nd(std::string_view name, const T* data, const hsize_t* dims, int rank) {
    detail::error_silencer quiet;
    const std::string n(name);
    const detail::handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    const detail::handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    if (space.get() < 0 || lcpl.get() < 0 || H5Pset_create_intermediate_group(lcpl.get(), 1) < 0)
      fail("set up dataset", n);
    constexpr scalar_type s = detail::scalar_type_of<T>();
    const detail::handle ds(
        H5Dcreate2(id_, n.c_str(), detail::h5_type(s, true), space.get(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Dclose);
    if (ds.get() < 0) fail("create dataset", n);
    if (H5Sget_simple_extent_npoints(space.get()) > 0 &&
        H5Dwrite(ds.get(), detail::h5_type(s, false), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail("write dataset", n);
  }

  void set_string_attr(std::string_view name, std::string_view v, std::string_view object) {
    detail::error_silencer quiet;
    const detail::handle t(H5Tcopy(H5T_C_S1), H5Tclose);
    if (t.get() < 0 || H5Tset_size(t.get(), H5T_VARIABLE) < 0 || H5Tset_cset(t.get(), H5T_CSET_UTF8) < 0)
      fail("make string type for attribute", name);
    const std::string s(v);
    const char* p = s.c_str();
    set_attr(name, t.get(), t.get(), &p, object);
  }

  /// Sets attribute `name` of the object `object` ("." the root, else a dataset path).
  void set_attr(std::string_view name, hid_t ftype, hid_t mtype, const void* v, std::string_view object = ".") {
    detail::error_silencer quiet;
    const std::string n(name), o(object);
    const htri_t e = H5Aexists_by_name(id_, o.c_str(), n.c_str(), H5P_DEFAULT);
    if (e < 0 || (e > 0 && H5Adelete_by_name(id_, o.c_str(), n.c_str(), H5P_DEFAULT) < 0))
      fail("replace attribute", o == "." ? n : o + "@" + n);
    const detail::handle sp(H5Screate(H5S_SCALAR), H5Sclose);
    const detail::handle a(
        H5Acreate_by_name(id_, o.c_str(), n.c_str(), ftype, sp.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (a.get() < 0 || H5Awrite(a.get(), mtype, v) < 0) fail("write attribute", o == "." ? n : o + "@" + n);
  }

  /// The attribute and its type, checked to be a single value of class `expected`.
  std::pair<detail::handle, detail::handle> open_attr(std::string_view name, H5T_class_t expected,
                                                      std::string_view object = ".") const {
    const std::string n(name), o(object);
    detail::handle a(H5Aopen_by_name(id_, o.c_str(), n.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (a.get() < 0) fail("open attribute", n);
    detail::handle t(H5Aget_type(a.get()), H5Tclose), sp(H5Aget_space(a.get()), H5Sclose);
    if (t.get() < 0 || sp.get() < 0) fail("query attribute", n);
    if (H5Tget_class(t.get()) != expected || H5Sget_simple_extent_npoints(sp.get()) != 1)
      fail("read attribute", n, "attribute has another type or is not a single value");
    return {std::move(a), std::move(t)};
  }

  template <class T>
  T get_attr(std::string_view name, H5T_class_t expected) const {
    detail::error_silencer quiet;
    const auto [a, t] = open_attr(name, expected);
    T v{};
    if (H5Aread(a.get(), detail::h5_type(detail::scalar_type_of<T>(), false), &v) < 0) fail("read attribute", name);
    return v;
  }

  std::filesystem::path path_;
  hid_t id_ = H5I_INVALID_HID;
};

}  // namespace twophase_sph::io

#elif defined(TWOPHASE_SPH_HAVE_HDF5)
#error "TWOPHASE_SPH_HAVE_HDF5 is defined but <hdf5.h> is not on the include path"
#endif
