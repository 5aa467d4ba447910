/* LD_PRELOAD shim for tests/app/write_faults.py: a file system that cannot allocate space
 * ahead (as NFS before v4.2), so that a full disk surfaces inside HDF5's own writes. */
#include <errno.h>
#include <sys/types.h>

int fallocate(int fd, int mode, off_t offset, off_t len) {
  (void)fd, (void)mode, (void)offset, (void)len;
  errno = EOPNOTSUPP;
  return -1;
}

int fallocate64(int fd, int mode, off_t offset, off_t len) { return fallocate(fd, mode, offset, len); }
