# Rig-log import and export (src/io): one executable per format, on small files the tests write
# and on the real measured files in tests/data/real.
rotortwin_add_test(NAME io_mat_test SOURCES MatReaderTest.cpp
  LIBS rotortwin_io PkgConfig::MATIO PkgConfig::HDF5 LABELS unit data)
rotortwin_add_test(NAME io_lvm_test SOURCES LvmReaderTest.cpp LIBS rotortwin_io
  LABELS unit data)
rotortwin_add_test(NAME io_csv_test SOURCES CsvReaderTest.cpp LIBS rotortwin_io LABELS unit)
rotortwin_add_test(NAME io_uff_test SOURCES UffFileTest.cpp LIBS rotortwin_io LABELS unit)
rotortwin_add_test(NAME io_wav_test SOURCES WavReaderTest.cpp
  LIBS rotortwin_io PkgConfig::SNDFILE LABELS unit)
rotortwin_add_test(NAME io_channelmap_test SOURCES ChannelMapTest.cpp LIBS rotortwin_io
  LABELS unit)
# The corpus replay also takes the project file: the workbench's reader is compiled in here
# (it needs only Qt Core), so that the replay runs in builds without the GUI layers.
# Its runs are run documents (twin/RunDocument.cpp, in rotortwin_twin).
rotortwin_add_test(NAME io_fuzz_corpus_test SOURCES FuzzCorpusReplayTest.cpp
  ${PROJECT_SOURCE_DIR}/src/workbench/Project.cpp
  ${PROJECT_SOURCE_DIR}/src/workbench/ProjectVersion1.cpp
  ${PROJECT_SOURCE_DIR}/src/workbench/FileSizeLimit.cpp
  ${PROJECT_SOURCE_DIR}/src/workbench/JsonBridge.cpp
  LIBS rotortwin_io rotortwin_model rotortwin_twin Qt6::Core LABELS unit)
rotortwin_add_test(NAME io_measured_vectors_test SOURCES MeasuredVectorsFileTest.cpp
  LIBS rotortwin_io LABELS unit)
rotortwin_add_test(NAME io_atomic_file_test SOURCES AtomicFileTest.cpp LIBS rotortwin_io
  rotortwin_model
  LABELS unit)
# Every reader on files cut at many byte offsets (real files and written ones): a named error or
# an exact prefix of the whole file, never filled-in samples.
# Release: about 25 s. Sanitizer pass: about 150 CPU-s (2.5-3 min on CI's 2 cores), so 2400 s
# rather than 8 x 600 s (a hang would otherwise hold the pass for 80 minutes). Not less: on this
# 2-core machine shared by 7 sessions (load 14) it had not finished in 1200 s.
rotortwin_add_test(NAME io_truncation_test SOURCES TruncationTest.cpp
  LIBS rotortwin_io rotortwin_model PkgConfig::MATIO PkgConfig::SNDFILE LABELS unit data TIMEOUT 600
  SANITIZER_TIMEOUT 2400)
# The readers through rotortwin-cli (cut files refused, the rate asked for with --rate).
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME io_cli_test SOURCES IoCliTest.cpp
    LIBS rotortwin_io PkgConfig::SNDFILE LABELS unit data)
  target_compile_definitions(io_cli_test PRIVATE ROTORTWIN_CLI="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(io_cli_test rotortwin-cli)
endif()
rotortwin_add_test(NAME io_vector_table_test SOURCES VectorTableTest.cpp LIBS rotortwin_io
  LABELS unit data)
# Inconsistent files per reader and class (header promising more, unequal channels, bad rate
# fields, NaN/Inf samples, time going back), made from the real files.
rotortwin_add_test(NAME io_inconsistency_test SOURCES InconsistencyTest.cpp
  LIBS rotortwin_io PkgConfig::MATIO LABELS unit data)
