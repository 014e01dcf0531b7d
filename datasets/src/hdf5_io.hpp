#pragma once
// Internal: small typed helpers over the HDF5 C++ API, shared by the data-set store and the sweep
// table. Every reader turns an HDF5 failure or a schema mismatch into a DataError naming the file
// and the object; HDF5's own error printing is switched off so that a corrupt file gives one clear
// message instead of a stack dump on stderr.
#include <H5Cpp.h>

#include <string>
#include <vector>

namespace roughsphere::datasets::detail {

/// Turns off HDF5's automatic error printing (C and C++ APIs). Idempotent, cheap.
void silence_hdf5();

/// The most useful line of an HDF5 exception ("H5Fopen failed: truncated file ...").
std::string hdf5_message(const H5::Exception& e);

/// Opens a file's bytes (read earlier with read_file_bytes) read-only as an in-memory image, after
/// checking the HDF5 signature. Throws DataError naming `file`.
H5::H5File open_image(const std::string& file, const std::string& bytes);

/// Creates (truncates) a file for writing; the caller writes to a temporary path. The file uses
/// the HDF5 1.8 object formats (readable by HDF5 >= 1.8 and h5py), whose metadata carry
/// checksums, and records no object times (same content, same bytes).
H5::H5File create_for_writing(const std::string& file);

/// A group without recorded times.
H5::Group create_group(H5::H5File& file, const std::string& name);

/// Where a reader is: the file, and the object inside it ("group 'ss-R25' attribute 'sigma_m'").
struct Where {
  const std::string& file;
  std::string object;
};
[[noreturn]] void fail(const Where& where, const std::string& message);

// ---- writing (file types are fixed little-endian IEEE / UTF-8 variable-length strings) ----
void write_string_attribute(H5::H5Object& object, const std::string& name, const std::string& value);
void write_double_attribute(H5::H5Object& object, const std::string& name, double value);
void write_int_attribute(H5::H5Object& object, const std::string& name, int value);
/// h5py's boolean convention: an 8-bit enum {FALSE = 0, TRUE = 1}.
void write_bool_attribute(H5::H5Object& object, const std::string& name, bool value);
void write_string_array_attribute(H5::H5Object& object, const std::string& name,
                                  const std::vector<std::string>& values);
/// A 1-D float64 data set with a `units` string attribute, stored as one chunk with the Fletcher32
/// checksum filter (a corrupted value is an error on reading, not a silently different number);
/// object times are not recorded, so the same content gives the same bytes.
void write_double_dataset(H5::Group& group, const std::string& name, const std::vector<double>& values,
                          const std::string& units);
void write_string_dataset(H5::Group& group, const std::string& name,
                          const std::vector<std::string>& values);

// ---- reading ----
std::vector<std::string> attribute_names(const H5::H5Object& object);
bool has_attribute(const H5::H5Object& object, const std::string& name);
std::string read_string_attribute(const H5::H5Object& object, const std::string& name, const Where& where);
/// Reads any integer or floating-point scalar as a double.
double read_double_attribute(const H5::H5Object& object, const std::string& name, const Where& where);
/// Accepts h5py's boolean enum and integers 0 / 1.
bool read_bool_attribute(const H5::H5Object& object, const std::string& name, const Where& where);
std::vector<std::string> read_string_array_attribute(const H5::H5Object& object,
                                                     const std::string& name, const Where& where);

struct Member {
  std::string name;
  H5O_type_t type;
};
/// The links of a group, in name order, with their object types.
std::vector<Member> members(const H5::Group& group);

/// Reads a 1-D numeric data set as doubles and its `units` attribute (required).
std::vector<double> read_double_dataset(const H5::Group& group, const std::string& name,
                                        std::string& units, const Where& where);
std::vector<std::string> read_string_dataset(const H5::Group& group, const std::string& name,
                                             const Where& where);

}  // namespace roughsphere::datasets::detail
