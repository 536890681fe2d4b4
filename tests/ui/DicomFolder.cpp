#include "DicomFolder.h"

#include <itkGDCMImageIO.h>
#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <itkMetaDataObject.h>

#include <cstdint>

namespace fm::ui::test {

void writeDicomSeries(const std::filesystem::path& folder, const std::string& uid,
                      const std::string& description, int slices, int size) {
  using Slice = itk::Image<std::int16_t, 3>;  // one slice thick: its origin is the slice position
  std::filesystem::create_directories(folder);
  const double gap = 2.0;
  for (int k = 0; k < slices; ++k) {
    auto image = Slice::New();
    Slice::SizeType extent{{itk::SizeValueType(size), itk::SizeValueType(size), 1}};
    image->SetRegions(Slice::RegionType(extent));
    const double origin[3] = {0, 0, k * gap};
    const double spacing[3] = {1, 1, gap};
    image->SetOrigin(origin);
    image->SetSpacing(spacing);
    image->Allocate();
    image->FillBuffer(-1000);
    if (k > 0 && k + 1 < slices) {
      for (int j = size / 4; j < 3 * size / 4; ++j)
        for (int i = size / 4; i < 3 * size / 4; ++i) image->SetPixel({{i, j, 0}}, 1200);
    }
    itk::MetaDataDictionary& dict = image->GetMetaDataDictionary();
    auto set = [&dict](const char* tag, const std::string& value) {
      itk::EncapsulateMetaData<std::string>(dict, tag, value);
    };
    set("0008|0016", "1.2.840.10008.5.1.4.1.1.2");  // CT Image Storage
    set("0008|0018", uid + "." + std::to_string(k + 1));
    set("0008|0060", "CT");
    set("0008|103e", description);
    set("0020|000d", "1.2.826.0.1.3680043.2.1125.1");
    set("0020|000e", uid);
    set("0020|0013", std::to_string(k + 1));
    set("0020|0032", "0\\0\\" + std::to_string(k * gap));
    set("0020|0037", "1\\0\\0\\0\\1\\0");
    set("0028|0004", "MONOCHROME2");
    set("0028|0030", "1\\1");
    set("0018|0050", std::to_string(gap));
    set("0028|1052", "0");
    set("0028|1053", "1");
    auto io = itk::GDCMImageIO::New();
    io->KeepOriginalUIDOn();
    io->SetMetaDataDictionary(dict);
    auto writer = itk::ImageFileWriter<Slice>::New();
    writer->SetImageIO(io);
    writer->SetInput(image);
    writer->SetFileName((folder / (uid + "_" + std::to_string(k + 1) + ".dcm")).string());
    writer->Update();
  }
}

}  // namespace fm::ui::test
