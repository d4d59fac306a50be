"""Files that appear whole or not at all: the tools' one way to write an output (the C++ side's is
src/dem/atomic_file.h). The new content goes under `path`.partial, is flushed to disk and renamed
over `path`: a reader - or a later run deciding whether a result exists - sees the old file or the
whole new one. A writer that raises leaves no partial file and the old file untouched."""
import os


def replace_atomically(path, write):
    """Calls write(partial) to create the new file under the temporary name `partial`, then puts it
    in place of `path` (creating the folder). If write raises, the exception propagates and no
    partial file is left; `path` is as it was."""
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    partial = path + ".partial"
    try:
        write(partial)
        with open(partial, "rb+") as f:
            os.fsync(f.fileno())
        os.replace(partial, path)
    except BaseException:
        if os.path.exists(partial):
            os.remove(partial)
        raise


def save_figure_atomically(fig, path, **savefig_args):
    """A matplotlib figure as the new content of `path`, in the format its name ends with."""
    fmt = os.path.splitext(path)[1].lstrip(".") or None
    replace_atomically(path, lambda partial: fig.savefig(partial, format=fmt, **savefig_args))


def write_atomically(path, text):
    """`text` as the new content of `path`."""
    def write(partial):
        with open(partial, "w") as f:
            f.write(text)
    replace_atomically(path, write)
