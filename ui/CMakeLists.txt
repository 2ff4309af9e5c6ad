# The Qt desktop application arrives with the desktop authoring tool issue; nothing to build yet.
