add_library(rigc_support STATIC Diagnostics.cpp)
