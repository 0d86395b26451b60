#include "io/Mat73Storage.h"

#include <hdf5.h>

namespace rotortwin::io
{

namespace
{

/// Closes an HDF5 identifier of any kind when it goes out of scope.
class Hid
{
public:
  using Closer = herr_t (*)(hid_t);
  Hid(hid_t id, Closer close)
    : m_id(id)
    , m_close(close)
  {
  }
  ~Hid()
  {
    if (m_id >= 0)
      m_close(m_id);
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  hid_t get() const { return m_id; }
  bool valid() const { return m_id >= 0; }

private:
  hid_t m_id;
  Closer m_close;
};

} // namespace

Mat73Storage mat73VariableStorage(const std::string& path, const std::string& name)
{
  // libhdf5 prints its error stack to stderr by default; the caller reports in its own words.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid())
    return Mat73Storage::Unknown;
  const std::string datasetPath = "/" + name;
  if (H5Lexists(file.get(), datasetPath.c_str(), H5P_DEFAULT) <= 0)
    return Mat73Storage::Unknown;
  H5O_info_t info;
  if (H5Oget_info_by_name(file.get(), datasetPath.c_str(), &info, H5P_DEFAULT) < 0 ||
      info.type != H5O_TYPE_DATASET)
    return Mat73Storage::Unknown;
  const Hid dataset(H5Dopen2(file.get(), datasetPath.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dataset.valid())
    return Mat73Storage::Unknown;
  // A dataset with no elements (MATLAB's empty matrix) needs no space.
  const Hid space(H5Dget_space(dataset.get()), H5Sclose);
  if (!space.valid())
    return Mat73Storage::Unknown;
  const hssize_t elements = H5Sget_simple_extent_npoints(space.get());
  if (elements == 0)
    return Mat73Storage::Whole;
  H5D_space_status_t status = H5D_SPACE_STATUS_ERROR;
  if (H5Dget_space_status(dataset.get(), &status) < 0)
    return Mat73Storage::Unknown;
  switch (status)
  {
    case H5D_SPACE_STATUS_ALLOCATED:
      return Mat73Storage::Whole;
    case H5D_SPACE_STATUS_PART_ALLOCATED:
      return Mat73Storage::Partial;
    case H5D_SPACE_STATUS_NOT_ALLOCATED:
      return Mat73Storage::None;
    default:
      return Mat73Storage::Unknown;
  }
}

} // namespace rotortwin::io
