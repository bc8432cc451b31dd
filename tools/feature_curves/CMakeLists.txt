add_executable(feature_curves main.cpp)
target_link_libraries(feature_curves PRIVATE Feature_curves::Feature_curves)
install(TARGETS feature_curves RUNTIME DESTINATION bin)
