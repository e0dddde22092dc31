/* free.c: releasing memory the library handed to the caller. */
#include <stdlib.h>

#include "shimmy/status.h"

void shm_free(void *p) { free(p); }
