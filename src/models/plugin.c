/* plugin.c: models from shared objects the user builds (model.h, "Plugin
 * models"): dlopen, the two exported symbols, the ABI version, and the
 * descriptor's validation, each failure a message naming the file. */
#include <dlfcn.h>
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "shimmy/model.h"

int shm_model_is_plugin_path(const char *name) {
  if (!name)
    return 0;
  const size_t n = strlen(name);
  return strchr(name, '/') != NULL || (n >= 3 && strcmp(name + n - 3, ".so") == 0);
}

static shm_status fail(void *handle, shm_error *err, const char *path, const char *what) {
  if (handle)
    dlclose(handle);
  return shm_error_set(err, SHM_EINVAL, "--model %s: %s", path, what);
}

shm_status shm_model_load(const char *path, const shm_model **model, void **handle,
                          shm_error *err) {
  *model = NULL;
  *handle = NULL;
  char msg[400];
  struct stat sb;
  if (!path || stat(path, &sb) != 0) {
    snprintf(msg, sizeof msg, "cannot open the plugin (%s)", strerror(errno));
    return fail(NULL, err, path ? path : "(null)", msg);
  }
  if (!S_ISREG(sb.st_mode))
    return fail(NULL, err, path, "not a file");
  /* dlopen searches the library path for a name without '/': the user
   * means the file in the working folder. */
  char local[4096];
  if (!strchr(path, '/')) {
    snprintf(local, sizeof local, "./%s", path);
  } else {
    snprintf(local, sizeof local, "%s", path);
  }
  dlerror();
  void *h = dlopen(local, RTLD_NOW | RTLD_LOCAL);
  if (!h) {
    const char *why = dlerror();
    snprintf(msg, sizeof msg, "not a loadable shared object (%s)", why ? why : "dlopen failed");
    return fail(NULL, err, path, msg);
  }
  const int *abi = (const int *)dlsym(h, SHM_PLUGIN_ABI_SYMBOL);
  if (!abi)
    return fail(h, err, path, "no symbol " SHM_PLUGIN_ABI_SYMBOL ": not a shimmy model plugin "
                "(it must define 'const int shm_plugin_abi = SHM_MODEL_ABI;')");
  if (*abi != SHM_MODEL_ABI) {
    snprintf(msg, sizeof msg, "built for model ABI %d, this shimmy loads ABI %d: rebuild it "
             "against this version's <shimmy/model.h>", *abi, SHM_MODEL_ABI);
    return fail(h, err, path, msg);
  }
  /* dlsym gives an object pointer; POSIX guarantees it converts to a
   * function pointer, copied bytewise for ISO C. */
  void *sym = dlsym(h, SHM_PLUGIN_MODEL_SYMBOL);
  if (!sym)
    return fail(h, err, path, "no function " SHM_PLUGIN_MODEL_SYMBOL ": not a shimmy model "
                "plugin (it must define 'const shm_model *shm_plugin_model(void)')");
  shm_plugin_model_fn entry;
  memcpy(&entry, &sym, sizeof entry);
  const shm_model *m = entry();
  if (!m)
    return fail(h, err, path, SHM_PLUGIN_MODEL_SYMBOL "() returned NULL");
  shm_error why;
  if (shm_model_validate(m, &why) != SHM_OK)
    return fail(h, err, path, why.msg);
  *model = m;
  *handle = h;
  return SHM_OK;
}

void shm_model_unload(void *handle) {
  if (handle)
    dlclose(handle);
}
