# One static library per layer, in dependency order (scripts/check-layers.sh
# enforces it on the includes): each links only the layers below it.
add_subdirectory(model)
add_subdirectory(ground)
add_subdirectory(analysis)
add_subdirectory(recorders)
add_subdirectory(scene)
add_subdirectory(studies)
add_subdirectory(io)
add_subdirectory(batch)
