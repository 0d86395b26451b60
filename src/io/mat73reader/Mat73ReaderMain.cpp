// rotortwin-mat73-reader: reads one MAT v7.3 (HDF5) file through libmatio and sends what it
// read to its parent through standard output (io/MatIsolatedReader.h says why and how). It is
// started by the rig-log reader, not by people.
#include "io/MatIsolatedReader.h"

int main(int argc, char** argv)
{
  return rotortwin::io::runMat73ReaderChild(argc, argv);
}
