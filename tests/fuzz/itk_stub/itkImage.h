#pragma once
/// @file itkImage.h
/// The fuzz build's stand-in for ITK's image header, seen only by fuzz_workspace's harness.
/// Debian's ITK headers refuse clang (itk_compiler_detection.h was generated for GCC only), and
/// the workspace loader reaches them only through the option structs' headers
/// (core/imaging/ImageTypes.h), where images appear as smart-pointer members and in declarations
/// the loader never calls. These declarations are enough for those headers; nothing here is
/// linked against ITK.
namespace itk {

template <typename T>
class SmartPointer {
  T* object_ = nullptr;
};

template <typename TPixel, unsigned int VImageDimension>
class Image {
 public:
  using Pointer = SmartPointer<Image>;
};

}  // namespace itk
