# The scenes the grid tests write and trace: name|kind|size|seed|grids|ray spaces|options...
set(grid_scenes
  "sphere|sphere-points|6|11|points|index,world|--voxel-size|0.5|--translate|1,2,3"
  "clusters|point-clusters|4|12|cluster_points|index"
  "fog|fog|12|13|density|index"
  "fogworld|fog|8|14|density|world|--voxel-size|0.5,0.25,2|--translate|-3,5,0.75"
  "sparse|near-empty|4|15|density|index"
  "levelset|level-set-sphere|10|16|surface|index")
