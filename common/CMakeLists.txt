tradeoff_library(tradeoff_common
  SOURCES input_error.cpp atomic_file.cpp staged_directory.cpp progress.cpp memory.cpp memory_budget.cpp
  DEPS Threads::Threads nlohmann_json::nlohmann_json)
