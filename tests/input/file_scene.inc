# Shared by the file-scene input cases of issue #41: the V-wound read from
# tests/scenes/v_wound.msh with its named faces and supports.
subsection Mesh
  set Generator = file
  set Mesh file = ../scenes/v_wound.msh
end
subsection Scene
  set Left wound face  = left flank
  set Right wound face = right flank
  set Supports         = bottom: fixed; left side: x; right side: x
end
