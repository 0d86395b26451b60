#pragma once
/// What libmatio reads from a MATLAB file, before it becomes channels: the variables' names and
/// the numeric ones as doubles. MatReader.cpp turns this into a RigLog; MAT v7.3 (HDF5) files
/// are read by the same function in a child process (MatIsolatedReader.h), because libhdf5 can
/// crash on a damaged file.

#include <cstddef>
#include <string>
#include <vector>

namespace rotortwin::io
{

/// One numeric variable of rank 1 or 2, column-major (rows x cols values), as doubles.
struct MatVariable
{
  std::string name;
  std::size_t rows = 0, cols = 0;
  bool complex = false;
  std::vector<double> re, im;
};

/// Receives what readMatContents finds, in file order: first every variable's name (the
/// known-dataset rate rule looks at them), then each numeric variable once it is read, and
/// warnings about skipped variables.
class MatContentsSink
{
public:
  virtual ~MatContentsSink() = default;
  virtual void names(const std::vector<std::string>& variableNames) = 0;
  virtual void variable(MatVariable&& variable) = 0;
  virtual void warning(const std::string& text) = 0;
};

/// Everything a sink received, kept in memory.
struct MatContents : MatContentsSink
{
  std::vector<std::string> variableNames;
  std::vector<MatVariable> variables;
  std::vector<std::string> warnings;

  void names(const std::vector<std::string>& n) override { variableNames = n; }
  void variable(MatVariable&& v) override { variables.push_back(std::move(v)); }
  void warning(const std::string& text) override { warnings.push_back(text); }
};

/// Reads the file at `path` through libmatio in this process. A variable that cannot be a
/// channel (struct, cell, char, ..., rank > 2) is an error naming it, or with skipUnsupported a
/// warning; an empty variable is a warning. Throws RigLogError for an unreadable file.
/// The layout check (MatFileLayout.h) must have passed before.
void readMatContents(const std::string& path, bool skipUnsupported, MatContentsSink& sink);

/// Bytes of data a variable may claim in a file of fileBytes: zlib (MAT v5 compressed, v7.3
/// deflate) packs at most about 1032:1, so anything above that is a damaged header.
double maxMatVariableBytes(double fileBytes);

} // namespace rotortwin::io
