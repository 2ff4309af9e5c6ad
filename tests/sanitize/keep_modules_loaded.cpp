// Linked into the GUI test programs in sanitizer builds only (CATLAS_SANITIZE). LeakSanitizer checks
// for leaks at exit, after Qt and Graphviz have dlclose()d their plugins: a leak inside an unloaded
// plugin then shows as "<unknown module>" and no suppression (tests/sanitize/lsan.supp) can name it.
// Defined in the executable, this dlclose interposes on libc's for every library, so plugins stay
// mapped to exit and every leak report names its library. Nothing is freed late that would be freed
// otherwise: the process is exiting.
extern "C" int dlclose(void*) { return 0; }
