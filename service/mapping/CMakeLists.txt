# mapping algorithms: filled in by their modules
