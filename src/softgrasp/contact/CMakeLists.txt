target_sources(softgrasp PRIVATE contact.cpp contact_frame.cpp friction_cone.cpp soft_finger.cpp)
