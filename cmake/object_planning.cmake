# object_planning: lazy search with vertex costs on the roadmap (paper III-C).
regrip_layer(object_planning)
target_link_libraries(regrip_object_planning PUBLIC regrip::roadmap)
