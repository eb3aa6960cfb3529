#include "ParaViewState.H"

#include "fileOps/fileOps.H"

#include <sstream>

namespace sphdem
{

namespace fs = std::filesystem;

void writeParaViewState(const fs::path& caseDir, const std::vector<StateSet>& sets, int dimension, double spacing)
{
    const std::string caseName = fs::absolute(caseDir).lexically_normal().filename().string().empty()
                                     ? fs::absolute(caseDir).lexically_normal().parent_path().filename().string()
                                     : fs::absolute(caseDir).lexically_normal().filename().string();
    std::ostringstream py;
    py << "# ParaView state for the sphdem case '" << caseName << "', written by isphDem.\n"
       << "#   paraview --script=VTK/" << caseName << ".py   or   pvpython VTK/" << caseName << ".py\n"
       << "# Water: point Gaussians coloured by p; grains: spheres scaled by d; walls: grey points.\n"
       << "import os\n"
       << "from paraview.simple import *\n\n"
       << "# The folder of this script (where the case was written, if run without __file__).\n"
       << "here = os.path.dirname(os.path.abspath(__file__)) if '__file__' in globals() else "
       << fs::absolute(caseDir / "VTK").lexically_normal() << "\n"
       << "view = GetActiveViewOrCreate('RenderView')\n";
    for (const StateSet& s : sets)
    {
        const std::string var = "set_" + std::to_string(&s - sets.data());
        py << "\n# " << s.name << " (" << kindName(s.kind) << ")\n"
           << var << " = PVDReader(registrationName='" << s.name << "', FileName=os.path.join(here, '" << s.name << ".pvd'))\n";
        switch (s.kind)
        {
            case ParticleKind::fluid:
                py << "shown = Show(" << var << ", view)\n"
                   << "shown.SetRepresentationType('Point Gaussian')\n"
                   << "shown.GaussianRadius = " << 0.5 * spacing << "\n"
                   << "ColorBy(shown, ('POINTS', 'p'))\n"
                   << "shown.RescaleTransferFunctionToDataRange(True, False)\n"
                   << "shown.SetScalarBarVisibility(view, True)\n";
                break;
            case ParticleKind::grain:
                py << "spheres = Glyph(registrationName='" << s.name << " spheres', Input=" << var << ", GlyphType='Sphere')\n"
                   << "spheres.OrientationArray = ['POINTS', 'No orientation array']\n"
                   << "spheres.ScaleArray = ['POINTS', 'd']\n"
                   << "spheres.ScaleFactor = 1.0  # the unit sphere has diameter 1: spheres of diameter d\n"
                   << "spheres.GlyphMode = 'All Points'\n"
                   << "shown = Show(spheres, view)\n"
                   << "shown.ColorArrayName = ['POINTS', '']  # solid colour (ColorBy(shown, None) fails in ParaView 5.11)\n"
                   << "shown.DiffuseColor = [0.55, 0.35, 0.2]\n"
                   << "shown.AmbientColor = [0.55, 0.35, 0.2]\n";
                break;
            case ParticleKind::wall:
                py << "shown = Show(" << var << ", view)\n"
                   << "shown.SetRepresentationType('Points')\n"
                   << "shown.ColorArrayName = ['POINTS', '']  # solid colour (ColorBy(shown, None) fails in ParaView 5.11)\n"
                   << "shown.DiffuseColor = [0.6, 0.6, 0.6]\n"
                   << "shown.AmbientColor = [0.6, 0.6, 0.6]\n"
                   << "shown.Opacity = 0.3\n";
                break;
        }
    }
    py << "\nGetAnimationScene().UpdateAnimationUsingDataTimeSteps()\n";
    if (dimension == 2) py << "view.InteractionMode = '2D'\n";
    py << "view.ResetCamera()\nRender()\n";
    fs::create_directories(caseDir / "VTK");
    writeFileAtomically(caseDir / "VTK" / (caseName + ".py"), [&](std::ostream& os) { os << py.str(); });
}

}  // namespace sphdem
