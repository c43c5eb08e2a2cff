add_library(rigc_support STATIC Diagnostics.cpp NameFilter.cpp OutputFiles.cpp)
