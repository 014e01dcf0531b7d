// placeholder (untracked, local build only)
