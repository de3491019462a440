# Force one decomposition branch; fails clearly when that branch is unavailable.
plugin: fixed
source: 2d                   # 2d | 3d (decomp=2d / decomp=3d set this)
