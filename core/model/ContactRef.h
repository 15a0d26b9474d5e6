#pragma once

namespace prehensile {

/// Where a contact is: finger, joint (-1 for the finger base / palm) and index on that link.
struct ContactRef {
    int finger = 0;
    int joint = -1;
    int contact = 0;
};

} // namespace prehensile
