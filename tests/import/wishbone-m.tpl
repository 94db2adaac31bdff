$---------------------------------------------------------------------MDI_HEADER
[MDI_HEADER]
 FILE_TYPE  =  'tpl'
 FILE_VERSION  =  4.0
 FILE_FORMAT  =  'ASCII'
$--------------------------------------------------------------------------UNITS
[UNITS]
 LENGTH  =  'meter'
 ANGLE  =  'degrees'
$-----------------------------------------------------------------------TEMPLATE
[TEMPLATE]
 TEMPLATE_NAME  =  '_double_wishbone'
$----------------------------------------------------------------------HARDPOINT
[HARDPOINT]
{hardpoint_name      x_value    y_value    z_value}
 hpl_lca_front      -0.150     -0.410     -0.187
 hpl_lca_rear        0.250     -0.410     -0.187
 hpl_lca_outer      -0.0098    -0.810     -0.187
 hpl_uca_front      -0.189     -0.46323    0.160
 hpl_uca_rear        0.211     -0.46323    0.160
 hpl_uca_outer       0.011     -0.75423    0.210
 hpl_tierod_inner   -0.190     -0.36844    0.00411
 hpl_tierod_outer   -0.150     -0.77161    0.01131
 hpl_wheel_center    0.000     -0.820      0.000
 hpr_lca_front      -0.150      0.410     -0.187
 hpr_lca_rear        0.250      0.410     -0.187
 hpr_lca_outer      -0.0098     0.812     -0.187
 hpr_uca_front      -0.189      0.46323    0.160
 hpr_uca_rear        0.211      0.46323    0.160
 hpr_uca_outer       0.011      0.75423    0.210
 hpr_tierod_inner   -0.190      0.36844    0.00411
 hpr_tierod_outer   -0.150      0.77161    0.01131
 hpr_wheel_center    0.000      0.820      0.000
 hps_rack_house_mount -0.190    0.0        0.00411
