target_sources(softgrasp PRIVATE
  dlr_hand.cpp
  hand.cpp
  joint.cpp
  soft_pad.cpp)
